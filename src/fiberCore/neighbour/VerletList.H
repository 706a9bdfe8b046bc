/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::VerletList

Description
    Verlet neighbour list with a skin (docs/model.md "Neighbour search"):
    the CellList is searched with range = cutoff + skin, and reused until the
    largest end-point displacement since that build exceeds skin/2. Every
    axis point is a convex combination of the two ends, so it has moved at
    most as far as the farther end; two axes have then approached by at most
    skin, and no pair outside cutoff + skin at the build can be closer than
    cutoff now: no contact is missed. A rebuild is also forced when the
    number of segments or any SegmentId changed (breakage) or after
    requestRebuild().

    Periodic wraps without a rebuild: a segment wrapped through a periodic
    face jumps by whole box lengths n L. The displacement since the build
    is taken modulo the box on each periodic axis (n = round(d/L): exact
    while the true displacement is below L/2, which the skin/2 rebuild
    and L > 2 (l_max + range) guarantee); the wrapped segment's reference
    ends move by n L, and every listed pair with a wrapped member gets its
    image shift changed by (n_i - n_j) L, as an integer number of box
    lengths (bit for bit the shift a rebuild would find).

    Affine reference (docs/core-contact.md section 10): with a linear flow
    u0 + G x given by setLinearFlow(), the reference ends follow the
    affine map x -> u0 t + F x, F = I + G t, of the build positions (t the
    time since the build, advanced by advance(dt)), and only the
    non-affine displacement delta = x - u0 t - F x_build counts. For any F, two axis points are at least
    sigma_min(F) |d_build| - 2 delta_max apart, so the list stays exact
    while 2 delta_max <= sigma(F) (cutoff + skin) - cutoff, sigma a
    Gershgorin lower bound of sigma_min(F). G must vanish on the periodic
    axes' columns (F maps each image shift onto itself), else
    setLinearFlow() throws. u0 = 0, G = 0 (the default) is the plain skin/2 test.

    Skin: fixed at construction, or changed by setSkin() for the next
    build; optimalSkin() is the cost rule of docs/core-contact.md section
    10 (a rebuild every s/(2 Delta) steps against a list that grows with
    cutoff + s). The pairs come sorted by (i, j), so the skin changes the
    cost, never the contact forces.

Usage
    VerletList list(par.ev.cutoffDistance(a, a, a), skin, box, 1);
    list.update(segments, ids);                  // each step
    addContactLoads(segments, v, w, list.pairs(), par, loads);
    // (pairs beyond the cut-off add nothing; contactPairs() lists the
    //  pairs closer than cutoff now, e.g. for statistics)

    \table
        Property | Description                             | Required | Default
        cutoff   | axis-axis contact distance [m]          | yes | (2 + hCut) a
        skin     | extra list range [m]; rebuild at skin/2 | yes | 0.5 a (suggested)
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_VerletList_H
#define fiberCore_VerletList_H

#include "neighbour/CellList.H"

namespace fiberCore
{

class VerletList
{
public:

    //- cutoff: axis-axis contact distance [m]; skin > 0 [m]
    VerletList
    (
        double cutoff,
        double skin,
        const PeriodicBox& box,
        int nExcluded = 1
    );

    //- Rebuild if needed; true when rebuilt
    bool update
    (
        const std::vector<Segment>& segments,
        const std::vector<SegmentId>& ids
    );

    //- Skin [m] (> 0) of the next build (the current list keeps its own)
    void setSkin(double skin);

    //- Advance the affine reference's time since the build by dt [s]
    void advance(double dt)
    {
        elapsed_ += dt;
    }

    //- A linear velocity field u0 + G x [m/s]
    struct LinearFlow
    {
        Vector3 u0 = Vector3::Zero();
        Matrix3 G = Matrix3::Zero();
    };

    //- The linear flow the reference ends of the next build follow
    //  (G(i, j) = du_i/dx_j); G's columns on periodic axes must be zero
    void setLinearFlow(const LinearFlow& flow);

    //- Least-squares fit of u0 + G x to the velocities v[k] at the
    //  segments' first ends, over the non-periodic axes only (G's periodic
    //  columns are zero); an axis without spread gets a zero column
    static LinearFlow fitLinearFlow
    (
        const std::vector<Segment>& segments,
        const std::vector<Vector3>& v,
        const PeriodicBox& box
    );

    //- Lower bound of the smallest singular value of F = I + E (E the
    //  affine deformation since the build): Gershgorin on
    //  F^T F - I = E + E^T + E^T E, less a rounding margin; 0 when F may
    //  be singular
    static double sigmaMinBound(const Matrix3& E);

    //- Number of updates that reused the list thanks to the affine map
    //  (the plain skin/2 test alone would have rebuilt)
    long nAffineReuses() const
    {
        return nAffineReuses_;
    }

    //- Skin of the current list [m]
    double skin() const
    {
        return skin_;
    }

    //- The skin that minimises the cost per step, docs/core-contact.md
    //  section 10: the root s of s^2 V'(c + s) = 2 beta Delta V(c), with
    //  V(r) = (4 pi/3) r^3 + 2 pi l r^2 + (pi/2) l^2 r the volume in which
    //  a randomly oriented axis of length l lies within r of another (the
    //  list grows as V(c + s); a build every s/(2 Delta) steps), clipped
    //  to [sMin, sMax]; l >> c gives s = sqrt(2 beta c Delta).
    //  cutoff c [m]; l: segment length [m]; Delta: largest end
    //  displacement per step [m]; beta: the cost of a build over that of
    //  one step's pass over a list of range c (> 0)
    static double optimalSkin
    (
        double cutoff,
        double l,
        double displacementPerStep,
        double beta,
        double sMin,
        double sMax
    );

    //- The largest skin a periodic box allows: L > 2 (l_max + cutoff +
    //  skin) on every periodic axis, with a 1 % margin (HUGE_VAL: none)
    static double largestSkin
    (
        double cutoff,
        double lMax,
        const PeriodicBox& box
    );

    //- Force a rebuild at the next update
    void requestRebuild()
    {
        valid_ = false;
    }

    //- Candidate pairs: those of the list (within cutoff + skin at the
    //  last build) that may be closer than cutoff now, sorted by (i, j).
    //  Each listed pair keeps its axis distance d_b at the build; now it
    //  is at least sigma(F) d_b - 2 delta_max (the argument of the rebuild
    //  test), so a pair with d_b > (cutoff + 2 delta_max)/sigma(F) cannot
    //  be in contact and is left out. The pairs dropped are beyond the
    //  cut-off: the contact forces, summed in this order, do not change
    const std::vector<NeighbourPair>& pairs() const
    {
        return pairs_;
    }

    //- All listed pairs (within cutoff + skin at the last build)
    const std::vector<NeighbourPair>& listedPairs() const
    {
        return listed_;
    }

    //- Narrow phase over the list: pairs closer than cutoff now
    void contactPairs
    (
        const std::vector<Segment>& segments,
        std::vector<NeighbourPair>& out
    ) const;

    //- Number of builds so far
    int nBuilds() const
    {
        return nBuilds_;
    }

    //- Segment wraps through a periodic face handled without a rebuild
    long nWraps() const
    {
        return nWraps_;
    }

    //- Benchmark hook: false treats a wrap as a motion (a rebuild, as
    //  before wraps were taken out), to measure what the update saves
    void unwrapImages(bool on)
    {
        unwrapImages_ = on;
    }

    //- Test hook, never for production runs: reuse the list whatever the
    //  displacement (a stale list, to show that a brute-force check fails)
    void freeze(bool on)
    {
        frozen_ = on;
    }

private:

    //- Take the periodic wraps since the build out of the displacement;
    //  false when some segment moved beyond skin/2 even so. Sets
    //  deltaMax_ and sigma_ (the bound's terms) when true
    bool unwrap(const std::vector<Segment>& segments);

    //- pairs_: the listed pairs with d_b <= (cutoff + 2 deltaMax_)/sigma_
    void prune();

    double cutoff_;
    double skin_;
    double nextSkin_;
    PeriodicBox box_;
    CellList cells_;
    bool valid_ = false;
    bool frozen_ = false;
    bool unwrapImages_ = true;
    int nBuilds_ = 0;
    long nWraps_ = 0;
    long nAffineReuses_ = 0;
    LinearFlow flow_;
    LinearFlow nextFlow_;
    double elapsed_ = 0.0;
    std::vector<NeighbourPair> listed_;
    std::vector<double> buildDistance_;
    std::vector<NeighbourPair> pairs_;
    double deltaMax_ = 0.0;
    double sigma_ = 1.0;
    std::vector<Vector3> ref0_;
    std::vector<Vector3> ref1_;
    std::vector<SegmentId> refIds_;

    //- Workspace: box lengths each segment wrapped by in this update
    std::vector<std::array<int, 3>> wrap_;
};

} // End namespace fiberCore

#endif
