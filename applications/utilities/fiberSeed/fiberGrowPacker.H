/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberGrowPacker

Description
    Dense packing of straight fibers (capsules of axis length L_f, radius
    a_f) by growth and collective relaxation (fiberSeed, packing grow;
    docs/fiberSeed.md "Algorithm"). Plain C++17 + Eigen.

    The fibers start at their full lengths but thin, all radii scaled by
    s0 < 1, at non-overlapping positions and directions given by the
    caller (fiberSeed: RSA of the thin fibers, directions from the
    orientation distribution, containment at the full size). Then, until
    s = 1:
      - relax: FIRE (Bitzek et al. 2006) on the centres and directions of
        all fibers at once, with the soft pair energy
        E = sum_pairs (1/2) delta^2, delta = max(0, sigma - r), r the
        axis-axis distance of two axis pieces (fiberCore::closestPoints),
        sigma = inflate s (a_i + a_j); the force on fiber i is delta n
        (n: unit, from j's closest point towards i's), its torque about
        the centre (x_i - c_i) ^ delta n, mass 1, moment of inertia
        L^2/12; the walls add the caller's penalty of the same stiffness
        on the axis ends. A move is limited to maxStep sigma_max per
        iteration (translation, and rotation times L/2) and then passed
        to the caller's constraint (cellZone: containment by rejection);
        rotations keep to the orientation's support;
      - grow: once the largest overlap delta/sigma (walls: penetration
        over inflate a) is below growTol, s <- min(1, s (1 + g)). The
        growth factor g adapts: halved when a relaxation took more than
        slowSweeps iterations, raised by half (up to gMax) when it took
        fewer than fastSweeps;
      - at s = 1 the relaxation goes on until delta/sigma < finalTol:
        the axis distance is then >= inflate (1 - finalTol)(a_i + a_j),
        above a_i + a_j for the defaults (1.002 x 0.999 = 1.000998), and
        likewise the ends' distance to the walls above a.
    It stops (done false) after maxSweeps iterations, or when g falls
    below gMin; sReached then tells how far it got.
    Pair list: Verlet list of the pairs of axis pieces (length
    <= 2 d_max; pieces rather than whole axes, so that nearly parallel
    neighbours touch at several points and the torques are smooth) of
    different fibers that come within 1.01 s (a_i + a_j) + skin, built
    from a uniform grid (cell edge >= piece length + d_max + skin:
    27-cell stencil), rebuilt when twice the largest displacement of an axis
    point plus the growth of sigma since the build exceeds skin: O(N) per
    iteration for a bounded number of neighbours per fiber.

    The result depends only on the input and the arithmetic order, which
    is fixed (serial loops): the same input gives the same packing.
    Periodic axes (setPeriodic; period hi - lo): the pieces are binned by
    their centres wrapped into [lo, hi), the grid's cells divide the
    period, the stencil wraps (each cell once), and every pair is taken in
    the minimum image of its piece centres, recomputed at each force
    evaluation (the period must exceed twice the grid edge, so that image
    is unique within the list's range). The centres are not wrapped
    during the run; the caller wraps them (seedRegion::wrap).

Usage
    fiberGrowPacker packer(L, a, lo, hi);   // lo, hi: the region's bounds
    packer.c = ...; packer.p = ...;         // start
    fiberGrowPacker::result r = packer.run(settings, constrain, restrict);

\*---------------------------------------------------------------------------*/

#ifndef fiberGrowPacker_H
#define fiberGrowPacker_H

#include "geometry/ClosestPoints.H"

#include <functional>
#include <cmath>
#include <vector>

class fiberGrowPacker
{
public:

    using Vector3 = fiberCore::Vector3;

    struct settings
    {
        //- Starting radius scale
        double s0 = 0.3;
        //- Radii seen by the relaxation, times s (< 1.01: the pair list)
        double inflate = 1.002;
        //- Largest delta/sigma before the next growth
        double growTol = 0.02;
        //- Largest delta/sigma at s = 1 (with inflate: no real overlap
        //  when (1 - finalTol) inflate > 1)
        double finalTol = 1e-3;
        //- Growth factor: start, bounds
        double g0 = 0.01;
        double gMin = 1e-5;
        double gMax = 0.02;
        //- Relaxation sweeps after a growth step that lower or raise g
        int slowSweeps = 2000;
        int fastSweeps = 100;
        //- Iterations in all before giving up
        long maxSweeps = 200000;
        //- Largest move per iteration over sigma_max
        double maxStep = 0.05;
        //- Verlet skin over d_max
        double skin = 0.3;
        //- FIRE
        double dt0 = 0.1;
        double dtMax = 0.3;
        //- Floor of the time step after FIRE's resets (the contact
        //  forces are not smooth: a smaller step stalls)
        double dtMin = 0.05;
        //- Log every so many iterations (0: never)
        long logEvery = 0;
        //- The caller's RSA start: centre trials per drawn direction
        //  (the direction is redrawn after so many failed trials)
        long directionTries = 1000;
    };

    struct result
    {
        //- Whether s = 1 was reached without overlap
        bool done = false;
        //- Largest s at which the relaxation met growTol (finalTol at 1)
        double sReached = 0;
        //- Iterations, pair-list builds, growth steps
        long sweeps = 0;
        long builds = 0;
        long steps = 0;
        //- Last largest delta/sigma and energy
        double maxOverlap = 0;
        double energy = 0;
        //- Last FIRE time step, fibers moved by the constraint in the
        //  last iteration
        double dt = 0;
        long nConstrained = 0;
    };

    //- Constraint of one fiber's move: (c, p) is the proposed position,
    //  (c0, p0) the current (allowed) one; set (c, p) to an allowed one
    //  and return true when it was changed (its velocity is then zeroed)
    using constraint = std::function
    <
        bool(int f, Vector3& c, Vector3& p, const Vector3& c0, const Vector3& p0)
    >;

    //- The part of a rotation (vector) that the orientation allows for a
    //  fiber of direction p
    using support = std::function<Vector3(const Vector3& p, const Vector3& w)>;

    //- Wall penalty of fiber f at (c, p) with its radius times inflate
    //  (containment at the full size): add the force (penetration times
    //  the inward normal) and its torque about c to F, T; return the
    //  largest penetration over inflate a_f (0: inside)
    using wall = std::function
    <
        double(int f, const Vector3& c, const Vector3& p, double inflate, Vector3& F, Vector3& T)
    >;

    //- Log line callback (iteration, s, g, max overlap, energy, pairs)
    using logger = std::function<void(const result&, double s, double g, size_t nPairs)>;

    //- Centres and unit directions, set by the caller before run()
    std::vector<Vector3> c;
    std::vector<Vector3> p;

private:

    std::vector<double> L_;
    std::vector<double> a_;
    double aMax_;
    Vector3 lo_;
    Vector3 hi_;

    //- Periodic axes (period hi_ - lo_)
    bool periodic_[3] = {false, false, false};

    //- The shift that brings y to its image nearest to x
    Vector3 imageShift(const Vector3& x, const Vector3& y) const
    {
        Vector3 s(Vector3::Zero());
        for (int i = 0; i < 3; ++i)
        {
            if (periodic_[i])
            {
                const double P = hi_[i] - lo_[i];
                s[i] = P*std::round((x[i] - y[i])/P);
            }
        }
        return s;
    }

    //- Axis pieces (length <= 2 d_max): fiber, centre offset along the
    //  axis, half length
    std::vector<int> pieceFiber_;
    std::vector<double> pieceOffset_;
    std::vector<double> pieceHalf_;

    //- Verlet list: piece pairs of different fibers
    std::vector<std::pair<int, int>> pairs_;

    //- The axis of piece o at the current position
    fiberCore::Segment pieceAxis(const int o) const
    {
        const int f = pieceFiber_[o];
        return fiberCore::Segment
        {
            c[f] + (pieceOffset_[o] - pieceHalf_[o])*p[f],
            p[f],
            2*pieceHalf_[o],
            0
        };
    }

    //- Positions at the last build, and s then
    std::vector<Vector3> cBuild_;
    std::vector<Vector3> pBuild_;
    double sBuild_ = 0;

    //- Build the pair list for radii scale s and the skin
    void build(double s, double skinLength);

    //- Forces and torques at scale s; returns the energy, sets the
    //  largest delta/sigma
    double forces
    (
        double s,
        double inflate,
        std::vector<Vector3>& F,
        std::vector<Vector3>& T,
        double& maxOverlap
    ) const;

public:

    //- The fibers' lengths and radii, and the bounds of all centres
    fiberGrowPacker
    (
        const std::vector<double>& L,
        const std::vector<double>& a,
        const Vector3& lo,
        const Vector3& hi
    );

    //- Grow from s0 to 1 (or as far as it gets)
    result run
    (
        const settings& set,
        const constraint& constrain,
        const support& allowed,
        const wall& walls,
        const logger& log
    );

    //- Make the axes with periodic[i] periodic (period hi - lo)
    void setPeriodic(const bool periodic[3])
    {
        for (int i = 0; i < 3; ++i)
        {
            periodic_[i] = periodic[i];
        }
    }

    //- Number of pairs in the current list
    size_t nPairs() const
    {
        return pairs_.size();
    }
};

#endif

// ************************************************************************* //
