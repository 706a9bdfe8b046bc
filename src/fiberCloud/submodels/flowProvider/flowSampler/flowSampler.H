/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::flowSampler

Description
    Where the sample points of a fiber lie on a flow mesh, for the
    mesh-based flow providers (frozen, timeSeries, live), and their
    sampling through one interpolation model, or two blended linearly
    (two time levels: the samples are linear in the fields, so blending
    the samples is sampling the blended fields).

    Point location (interpolation models with perPoint(), cellPoint):
    first the fast path of the model (sampleInCell) in the previous
    point's cell, then in the cell of the point's segment (nearest
    segment, searched forward; same mesh only), then in the cells of a
    walk from the previous point's cell through the face whose plane the
    point lies farthest beyond (at most 8 cells, interior faces only: the
    cell that holds the point, as the search would find it), then such a
    walk from the segment's cell with the point's periodic image next to
    that cell (same mesh only), then, for a point beyond the bounding box
    whose walk left through a cyclic face, its periodic images (in the
    search's order) walked from the cell beyond that face; otherwise
    meshSearch::findCell by a face walk from the cell of the fiber's first
    segment for the first point, from the previous point's cell after that
    (the samples run along the chain); the octree search when the walk
    fails; then the point mapped by the mesh's cyclic transforms (the
    chains are unwrapped, see periodicShifts.H; across a rotational
    cyclic the sampled velocity, rotation rate and velocity gradient are
    rotated back into the unwrapped frame, the viscosity is kept); a
    point outside the
    domain after that takes the values of the nearest cell centre and is
    counted (nOutside).

    Segment cells (cellCentreGradient): each sample point belongs to the
    segment nearest to it (searched forward along the chain, as the
    samples are in chain order); the segment's cell is its particle's
    cell when the fiber case's mesh is the flow mesh, else its centre is
    located once per step by octree search. The point is shifted into the
    periodic image next to that cell.

    The segment cells seed the search only when the fiber case's mesh is
    the flow mesh (same cell count and cell centres to 1e-9 of the domain
    size: in a parallel run also a processor's part of a flow case
    decomposed like the fiber case), or when the fiber case's
    cellProcAddressing maps its cells onto the flow mesh (a parallel run
    reading the undecomposed flow case of the fiber case's undecomposed
    mesh: every mapped cell centre within that tolerance; flowCaseParts.H);
    on another mesh every location is an octree search. In a parallel run
    a segment's cell is used only when its centre (its periodic image
    next to the cell) lies in it (behind every face plane, to 1e-9 of the
    cell's size and place): the centre of a
    segment held by another processor (a fiber across processors) is
    located instead, and on a processor's part of the flow case it lies
    outside: counted (nOutside), which stops the run
    (fiberParallel::stepFiber).

    Coverage (another mesh only: on the fiber case's own mesh a point
    outside is a fiber beyond an outlet or a wall, which the cloud
    handles): a sample point that lies in the fiber case's mesh but
    outside the flow mesh is a point where the fibers move and the flow
    case has no flow (it gets the nearest cell's values). Points outside
    both meshes (fibers leaving through outlets, parked beyond walls) do
    not count, nor do points in a sliver where the two discretisations of
    a curved wall differ beyond a share of maxOutsideShare. checkCoverage
    (at start-up) stops with a FatalIOError when the bounding boxes do not
    overlap or when more than maxOutsideShare of the cloud's segment
    centres lie outside the flow mesh; during the run a step whose
    uncovered samples exceed maxOutsideShare of the step's samples stops
    the run (FatalError naming the time, the share and the flow case): at
    once when they exceed that share of the previous step's sample count,
    else at the start of the next step, when the step's count is known.
    The default share, 0.5, is where most of what the fibers see is not
    the flow case's flow: the result is no longer a result of that flow.

SourceFiles
    flowSampler.C

\*---------------------------------------------------------------------------*/

#ifndef flowSampler_H
#define flowSampler_H

#include "fvMesh.H"
#include "meshSearch.H"
#include "interpolationModel.H"
#include "periodicShifts.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class flowSampler Declaration
\*---------------------------------------------------------------------------*/

class flowSampler
{
    // Private data

        const fvMesh& flowMesh_;

        //- The fiber case's mesh
        const fvMesh& fiberMesh_;

        //- Largest share of a step's samples in the fiber case's mesh
        //  and outside the flow mesh (1: no check)
        const scalar maxShare_;

        //- The flow's source and the share's keyword, for messages
        const string source_;
        const string shareKeyword_;

        //- Point location on the flow mesh
        meshSearch search_;

        //- Transforms of the flow mesh's periodic (cyclic) pairs
        List<periodicTransform> shifts_;

        //- Translations only: within this squared distance of its cell's
        //  centre a point is its own nearest image (0: test every one)
        scalar identityRadius2_;

        //- The flow mesh's bounding box, grown by 1e-6 of its size: a
        //  point beyond it is in no cell
        boundBox searchBox_;

        //- The fiber case's cells are the flow mesh's cells (through
        //  cellMap_ when it is not empty)
        bool sameMesh_;

        //- The flow cell of each fiber case cell (cellProcAddressing;
        //  empty: the same numbering)
        labelList cellMap_;

        //- A segment's cell is checked to hold its centre (parallel)
        bool checkCentres_;

        //- Seed of the next point location (flow mesh cell, -1: none)
        mutable label seed_;

        //- The fiber of the next samples (setFiber; nSeg_ 0: none)
        mutable std::vector<label> fiberCells_;
        mutable const fiberCore::Vector3* x_;
        mutable const fiberCore::Vector3* p_;
        mutable const double* l_;
        mutable int nSeg_;

        //- Per segment: flow cell (-2: not located yet) and the
        //  transform (index in shifts_, -1: none) of its points into the
        //  cell's periodic image
        mutable std::vector<label> segCell_;
        mutable std::vector<label> segShift_;

        //- Per segment (cellCentreGradient): its centre lies in the
        //  fiber case's mesh and outside the flow mesh
        mutable std::vector<char> segUncovered_;

        //- Sample points found outside the flow domain
        mutable label nOutside_;

        //- Most cells a sample walk visits before the search takes over
        static const label maxWalk_ = 8;

        //- The current step (fiber case's time index), its samples and
        //  those in the fiber case's mesh outside the flow mesh; the
        //  previous step's sample count
        mutable label stepIndex_;
        mutable label nStep_;
        mutable label nStepUncovered_;
        mutable label nPrevStep_;

        //- The time name at the end of the current step
        mutable word stepTime_;


    // Private Member Functions

        //- Locate pt (from hint): its cell, position and transform
        //  (index in shifts_, -1: none); cell -1 outside
        label locate
        (
            const point& pt,
            const label hint,
            point& at,
            label& xf
        ) const;

        //- The image of pt by transform xf (-1: pt)
        point image(const point& pt, const label xf) const
        {
            return xf < 0 ? pt : shifts_[xf].map(pt);
        }

        //- A sample at the image of a point back into the unwrapped
        //  frame (transform xf): u and Omega by R^T, gradU by R^T G R
        void rotateBack(fiberCore::FlowSample& s, const label xf) const;

        //- The flow cell of segment k (located on first use)
        label segmentCell(const int k) const;

        //- The transform (index in shifts_, -1: none) taking pc to its
        //  image nearest to the centre of cell celli
        label nearestImage(const point& pc, const label celli) const;

        //- Point pt (outside the flow mesh) lies in the fiber case's mesh
        bool inFiberMesh(const point& pt) const;

        //- The flow cell of fiber case cell celli (same mesh; -1 stays)
        label mapped(const label celli) const
        {
            return (celli < 0 || cellMap_.empty()) ? celli : cellMap_[celli];
        }

        //- Flow cell celli holds pt: behind each face plane to a margin
        //  of 1e-9 of the cell's size and distance from the origin
        bool centreInCell(const point& pt, const label celli) const;

        //- Start the counts of a new step (checking the last one's)
        void startStep() const;

        //- Count one uncovered sample (may stop the run)
        void uncovered() const;

        //- Stop: the step's uncovered samples nU of n
        void stopUncovered(const label nU, const label n, const bool done)
            const;

        //- Advance k to the segment nearest to xq, forward along the chain
        //  (the samples are in chain order)
        inline void advanceToNearestSegment
        (
            const fiberCore::Vector3& xq,
            int& k
        ) const;

        //- The fast path of sample(): sample a at pt (xq) into s in the
        //  previous point's cell hint, else (same mesh) in the cell of the
        //  point's segment (advancing k), setting at and xf; that cell, or
        //  -1 when the point is in neither
        inline label sampleFastPath
        (
            const interpolationModel& a,
            const fiberCore::Vector3& xq,
            const point& pt,
            const label hint,
            int& k,
            fiberCore::FlowSample& s,
            point& at,
            label& xf
        ) const;

        //- The fast path in the face neighbours of celli, walking through
        //  the face whose plane pt lies farthest beyond, at most maxWalk_
        //  cells: the cell where a.sampleInCell took pt, or -1 (a walk
        //  that reaches a boundary face, returned in exitFace, or does
        //  not end)
        inline label sampleByWalk
        (
            const interpolationModel& a,
            const point& pt,
            label celli,
            fiberCore::FlowSample& s,
            label& exitFace
        ) const;

        //- pt (beyond the bounding box) left the mesh through the cyclic
        //  face exitFace: its periodic images, in shifts_'s order, tried
        //  from the cell beyond that face (a walk); cell, at and xf as
        //  in sampleFastPath, or -1 (also for a face of no cyclic patch)
        inline label sampleAcrossCyclic
        (
            const interpolationModel& a,
            const point& pt,
            const label exitFace,
            fiberCore::FlowSample& s,
            point& at,
            label& xf
        ) const;

        //- The walks after the fast path: from hint with pt, then (same
        //  mesh) from the cell of segment k with the image of pt next to
        //  it; the cell, at and xf as in sampleFastPath, or -1
        inline label sampleWalks
        (
            const interpolationModel& a,
            const point& pt,
            const label hint,
            const int k,
            fiberCore::FlowSample& s,
            point& at,
            label& xf
        ) const;

        //- A point pt outside the flow domain: the values of the nearest
        //  cell centre (a, blended with b by wb through sb), counted
        inline void sampleNearestCell
        (
            const interpolationModel& a,
            const interpolationModel* b,
            const scalar wb,
            const point& pt,
            const bool counting,
            fiberCore::FlowSample& s,
            fiberCore::FlowSample& sb
        ) const;


public:

    // Constructors

        //- Construct on the flow mesh, for fibers on the fiber mesh;
        //  coverage checks with maxOutsideShare < 1 on another mesh
        //  (source names the flow in messages, shareKeyword the keyword)
        flowSampler
        (
            const fvMesh& flowMesh,
            const fvMesh& fiberMesh,
            const scalar maxOutsideShare = 1,
            const string& source = string(),
            const string& shareKeyword = string()
        );


    // Member Functions

        bool sameMesh() const
        {
            return sameMesh_;
        }

        label nOutside() const
        {
            return nOutside_;
        }

        //- The fiber case cells are mapped by cellProcAddressing
        bool mappedCells() const
        {
            return !cellMap_.empty();
        }

        //- The flow cell of fiber case cell celli where a point location
        //  may start (same mesh), else -1
        label hintCell(const label celli) const
        {
            return sameMesh_ ? mapped(celli) : -1;
        }

        //- The flow mesh's cell of cell celli of the fiber case's mesh:
        //  celli itself on the same mesh, else the cell holding its
        //  centre (octree search; outside the flow mesh the nearest
        //  cell). For occasional checks, not per sample
        label flowCell(const label celli) const;

        //- At start-up (another mesh): stop with a FatalIOError (coeffs:
        //  the provider's, keyword case) when the meshes' bounding boxes
        //  do not overlap or more than maxOutsideShare of the segment
        //  centres of the fiber case's clouds lie outside the flow mesh
        void checkCoverage(const dictionary& coeffs) const;

        //- The fiber of the next sample() calls: the cells of its segments
        //  (fiber case mesh), hinges x[0..N], directions and lengths
        //  (pointers valid until the next setFiber)
        void setFiber
        (
            const labelUList& cells,
            const fiberCore::Vector3* x,
            const fiberCore::Vector3* p,
            const double* l
        ) const;

        //- Sample n points into out through a, blended with b by weight
        //  wb (b may be null: wb unused)
        void sample
        (
            const interpolationModel& a,
            const interpolationModel* b,
            const scalar wb,
            const fiberCore::Vector3* x,
            const int n,
            fiberCore::FlowSample* out
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
