/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::FiberSet

Description
    The state of all fibers (docs/model.md "Fibers"), stored as a structure
    of arrays that is contiguous per fiber:
      - segments (directions p, lengths l, rates v w, AB2 history) of fiber
        f are the global indices segBegin(f) .. segBegin(f+1)-1;
      - hinges of fiber f are hingeBegin(f) .. hingeBegin(f)+N_f, with
        hingeBegin(f) = segBegin(f) + f (each fiber has N_f + 1 hinges).
    Global segment indices are what SegmentLoads and toSegments() use; a
    split (breakage) keeps every global segment index unchanged.

    v[k] is the velocity of the start hinge of segment k, w[k] its angular
    velocity, both from the last chain solve; vHist/wHist are the rates the
    Adams-Bashforth 2 scheme extrapolates from (written by the integrator,
    kept here so that a restart can write them).

Usage
    FiberSet fibers;
    FiberMaterial glass{15e-6, 72e9, 2e9};
    int f = fibers.addStraightFiber(x0, p, L, nSeg, glass);
    std::vector<Segment> segs;
    fibers.toSegments(segs);

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_FiberSet_H
#define fiberCore_FiberSet_H

#include "geometry/Segment.H"
#include <vector>

namespace fiberCore
{

//- Material and cross-section of one fiber
struct FiberMaterial
{
    //- Diameter d [m]
    double d = 0;

    //- Young's modulus E [Pa]
    double E = 0;

    //- Ultimate (bending) strength sigmaU [Pa]
    double sigmaU = 0;

    //- Area moment I = pi d^4/64 [m^4]
    double areaMoment() const;
};


class FiberSet
{
public:

    // Data (flat arrays, see Description)

        //- Hinge positions, N_f + 1 per fiber
        std::vector<Vector3> x;

        //- Unit directions, one per segment
        std::vector<Vector3> p;

        //- Segment lengths
        std::vector<double> l;

        //- Start-hinge velocity and angular velocity of the last solve
        std::vector<Vector3> v;
        std::vector<Vector3> w;

        //- AB2 history: rates of the previous step
        std::vector<Vector3> vHist;
        std::vector<Vector3> wHist;

        //- Per fiber: vHist/wHist valid (else the next AB2 step is Euler)
        std::vector<char> hasHistory;

        //- Per fiber: the step [s] that made vHist/wHist; 0: the same as
        //  the next step (constant-step AB2)
        std::vector<double> dtHist;

        //- Per fiber material
        std::vector<FiberMaterial> material;

        //- Per fiber unique id
        std::vector<long> id;

        //- Segment offsets, size nFibers()+1
        std::vector<int> segOffset{0};

        //- Next unused fiber id
        long nextId = 0;


    // Construction

        //- Append a fiber with start hinge x0, directions p (normalised
        //  here unless normalise is false: the caller's unit vectors kept
        //  bit for bit) and lengths l; returns its fiber index. id < 0:
        //  next id
        int addFiber
        (
            const Vector3& x0,
            const std::vector<Vector3>& dirs,
            const std::vector<double>& lengths,
            const FiberMaterial& m,
            long fiberId = -1,
            bool normalise = true
        );

        //- Append a straight fiber of contour length L in nSeg equal segments
        int addStraightFiber
        (
            const Vector3& x0,
            const Vector3& dir,
            double L,
            int nSeg,
            const FiberMaterial& m,
            long fiberId = -1
        );


    // Access

        int nFibers() const
        {
            return int(segOffset.size()) - 1;
        }

        //- Total number of segments
        int nSegments() const
        {
            return segOffset.back();
        }

        //- Number of segments of fiber f
        int nSegments(int f) const
        {
            return segOffset[f + 1] - segOffset[f];
        }

        //- Global index of the first segment of fiber f
        int segBegin(int f) const
        {
            return segOffset[f];
        }

        //- Index into x of the first hinge of fiber f
        int hingeBegin(int f) const
        {
            return segOffset[f] + f;
        }

        //- Largest segment count of any fiber
        int maxSegments() const;

        //- Contour length of fiber f
        double contourLength(int f) const;

        //- Angle at local hinge h (1..N_f-1) of fiber f, between segments
        //  h-1 and h (atan2 form: accurate at 0 and pi)
        double hingeAngle(int f, int h) const;

        //- Segment (capsule) view of global segment k of fiber f
        Segment segment(int f, int k) const;

        //- All segments in global segment order (cleared and filled)
        void toSegments(std::vector<Segment>& out) const;

        //- Fiber index owning global segment k (binary search)
        int fiberOf(int k) const;

        //- Velocity of the point at arm r from the start hinge of global
        //  segment k, from the last solve: v_k + w_k x r (friction)
        Vector3 pointVelocity(int k, const Vector3& r) const
        {
            return v[k] + w[k].cross(r);
        }


    // Edit

        //- Rebuild hinges 1..N of fiber f from its first hinge:
        //  x_{i+1} = x_i + l_i p_i (the chain never stretches)
        void rebuildHinges(int f);

        //- Split fiber f at local hinge h (1..N_f-1): the pieces become
        //  fibers f and f+1 (later fibers shift by one), both with new
        //  unique ids; the hinge is duplicated, segments keep their global
        //  indices and data. Returns f+1
        int splitFiber(int f, int h);

        //- Make fiber f's hinges continuous across a periodic box of edge
        //  lengths box (a component <= 0 is not periodic): each hinge is
        //  moved by whole box lengths to lie within half a box of the
        //  previous one; p and l are left unchanged
        void unwrapPeriodic(int f, const Vector3& box);
};

} // End namespace fiberCore

#endif
