/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberChainMap

Description
    The map between the cloud's particles (one fiberSegment per rigid
    segment) and the core's chains (fiberCore::FiberSet).

    gather: the segments are grouped by fiberId and ordered by
    segmentIndex; a fiber's first hinge is x_0 = c_0 - (l_0/2) p_0, the
    others are rebuilt from it (x_{i+1} = x_i + l_i p_i), so the chain is
    consistent whatever roundoff the particle positions carry (a segment
    parked on a boundary face, status >= statusOutlet, is skipped: the
    first hinge then comes from the first segment at its centre). Across a
    rotational cyclic, a particle beyond it holds its direction and rates
    in its own cell's frame: they are mapped into the frame of the chain's
    reference particle. Rates, AB2 history and the split family come from
    the particle fields.

    scatter: each particle is tracked to its segment's new centre
    (particle::track through the internal faces; a segment that stops on a
    boundary face short of its centre is relocated by an octree search,
    mapped back into the mesh across a cyclic pair when it left through
    one, see periodicShifts.H) and takes its new direction (rotated with
    the map across a rotational cyclic). The chains stay unwrapped. A
    centre outside the mesh parks the particle on the boundary face where
    it stopped: statusOutlet beyond an outlet (setOutlets, the cloud's
    outletPatches), statusBeyondWall beyond any other boundary. A fiber whose segments are all beyond outlets is
    removed. In a 2-D mesh (empty patches) the centres keep their
    out-of-plane coordinate.

    2-D planar mode (planarMode(mesh): on for a mesh with one empty
    direction, the plane's normal that direction): gather projects the
    directions into the plane, the rates v, vHist into it and w, wHist
    onto its normal, where they are not there already (only input that was
    seeded or written out of the plane: the core keeps the plane exactly,
    docs/model.md "2-D planar mode"), and says so in the log (once); such a
    chain is rebuilt in the plane of its reference segment's centre, and
    scatter moves its segments onto that plane (once: afterwards they keep
    their out-of-plane coordinate as above). A direction along the normal
    stops the run.

    Fibers are stepped and tracked in the order of the cell of their
    segment 0 (mesh data of neighbouring fibers stays in cache; no result
    depends on it).

    Persistent data path (dataPath persistent, the default on a 3-D mesh;
    docs/openfoam-layer.md "The data path"): the FiberSet is the state and
    persists across steps; the particles are its view. Each segment keeps
    the cell of its centre (cell_), found each step by a face-neighbour
    walk from its old cell (a findCell fallback, counted, when the walk
    does not end in maxWalk steps). A fiber none of whose segment centres
    leaves the mesh by the walk is not tracked: its particles are stale.
    In serial the walk goes through translational cyclic faces (wrap_:
    each segment keeps the transform of its centre's image, image_; when
    segment 0 crossed, the next gather moves the chain to its image as a
    gather from the particles would). A fiber with a centre beyond any
    other boundary face (a wall, outlet, rotational cyclic; any cyclic in
    parallel), or with a parked segment, takes the particle path above for
    that step
    (its particles are tracked, relocated, parked or removed) and is
    re-gathered from its particles in the next gather, exactly as every
    fiber is on the particle path. syncParticles() moves every stale
    particle to its segment and writes its fields (writes; after outlet
    removals and splits), and the next gather then reads every fiber from
    the particles, as a restart from that time does: restarts stay bit
    for bit. dataPath particles (and a 2-D mesh) gathers and tracks every
    fiber every step.

    In a parallel run on the persistent path, fibers across processor cuts
    are fiberStraddle's (its hooks here are marked "parallel hook
    (fiberStraddle.H)"): the owner gathers them with proxies of the other
    processors' segments, scatter defers them to one exchange, syncs make
    their particles on the processors holding them.

SourceFiles
    fiberChainMap.C

\*---------------------------------------------------------------------------*/

#ifndef fiberChainMap_H
#define fiberChainMap_H

#include "Cloud.H"
#include "fvMesh.H"
#include "fiberSegment.H"
#include "periodicShifts.H"
#include "fiberCrossingRecords.H"
#include "state/FiberSet.H"
#include "geometry/PlanarMode.H"
#include <memory>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberStraddle;

/*---------------------------------------------------------------------------*\
                        Class fiberChainMap Declaration
\*---------------------------------------------------------------------------*/

class fiberChainMap
{
    // parallel hook (fiberStraddle.H): fibers across processors
    friend class fiberStraddle;

    // Private data

        const fvMesh& mesh_;

        //- The fibers of the last gather (with their AB2 history)
        fiberCore::FiberSet fibers_;

        //- The particle of each segment of fibers_ (global segment order)
        std::vector<fiberSegment*> segs_;

        //- Per segment: split family (-1: none) and the index in it
        std::vector<label> family_;
        std::vector<label> familyIndex_;

        //- The fibers by the cell of their segment 0 (empty after a split:
        //  then in index order)
        std::vector<int> order_;

        //- Transforms of the mesh's periodic (cyclic) patch pairs
        const List<periodicTransform> shifts_;

        //- Some of them rotate
        const bool rotational_;

        //- Per patch: an outlet (default: every patch of type "patch")
        boolList isOutlet_;

        //- The fibers removed at outlets by the last scatter
        std::vector<fiberCrossingRecords::outletExit> exits_;

        //- The ids of the fibers with a segment parked beyond a boundary
        //  that is no outlet, after the last scatter
        std::vector<label> parked_;
        //- 2-D planar mode (off on a 3-D mesh)
        const fiberCore::PlanarMode planar_;

        //- Planar mode, per segment: its fiber's directions were projected
        //  in this gather (scatter then moves the segment onto the plane
        //  of the chain instead of keeping its out-of-plane coordinate)
        std::vector<char> toPlane_;

        //- Planar mode: segments projected into the plane so far (and at
        //  the one log line), largest out-of-plane part of a direction
        label nProjected_;
        label nProjectedLogged_;
        scalar maxOutOfPlane_;


        // The persistent data path

            //- On: the FiberSet persists, particles synchronised on demand
            const bool persistent_;

            //- The next gather reads every fiber from the particles
            bool fullGather_;

            //- The next scatter moves every particle (a split renumbered
            //  the fibers)
            bool moveAll_;

            //- Per fiber: its particles hold its state (moved by the last
            //  scatter or sync); else stale
            std::vector<char> live_;

            //- Per segment: the cell of its centre
            labelList cell_;

            //- Translational cyclics, serial: a fiber across a cyclic pair
            //  stays on the persistent path (its walks go through the
            //  cyclic faces); off with rotational cyclics and in parallel
            bool wrap_;

            //- Per segment (wrap_): the transform (index in shifts_, -1:
            //  none) that maps its unwrapped centre to the image cell_
            //  holds
            std::vector<label> image_;

            //- The walk's face planes, contiguous per cell: cell c's are
            //  planes_[cellWalk_[c].begin .. cellWalk_[c].end-1]
            struct facePlane
            {
                vector n;       //!< unit normal out of the cell
                scalar d;       //!< n & face centre
                label next;     //!< the cell beyond (-1: a boundary
                                //!< face; -2 - c: a translational cyclic
                                //!< face, c the cell across it, wrap_)
            };
            std::vector<facePlane> planes_;

            //- Per cell, the walk's first read: an axis-aligned box inside
            //  every one of its face planes with a margin (a point in it is
            //  behind them all, as the plane scan would find) and its
            //  planes' range [begin, end) in planes_
            struct cellWalk
            {
                point lo;
                point hi;
                label begin;
                label end;
            };
            std::vector<cellWalk> cellWalk_;

            //- The mesh's bounding box: a point outside is in no cell
            boundBox bounds_;

            //- Counters: segment walks, findCell fallbacks, fiber steps on
            //  the particle path, syncs of all particles
            label nWalks_;
            label nFallbacks_;
            label nParticleSteps_;
            label nSyncs_;


        // Workspace (kept between steps)

            struct segmentRef
            {
                label fiberId;
                label index;
                fiberSegment* s;
            };
            std::vector<segmentRef> byFiber_;
            std::vector<fiberSegment*> chain_;
            std::vector<fiberCore::Vector3> dirs_;
            std::vector<label> xform_;
            std::vector<double> lengths_;
            std::vector<label> newCells_;
            std::vector<label> newImages_;

        //- Parallel run on the persistent path: fibers across processors
        //  (parallel hook, fiberStraddle.H); null otherwise
        std::unique_ptr<fiberStraddle> straddle_;


    // Private Member Functions

        //- Sort the particles by (fiberId, segmentIndex) into byFiber_
        void sortSegments(Cloud<fiberSegment>& cloud);

        //- Check chain_ (indices 0..n-1, one diameter) and fill dirs_,
        //  lengths_
        void readChain(const label fiberId, const word& cloudName);

        //- Rates and AB2 history of chain segment i into FiberSet
        //  segment k (rotated where the chain was unwrapped)
        void readRates(const label i, const int k);

        //- The first segment of chain_ whose particle is at its centre
        label referenceSegment() const;

        //- The first hinge of chain_ from its segment ref
        fiberCore::Vector3 firstHinge(const label ref) const;

        //- Across a rotational cyclic: the transform of each segment of
        //  chain_ into the frame of segment ref (xform_), dirs_ mapped
        void unwrapRotational(const fiberCore::Vector3& x0, const label ref);

        //- Planar mode: project dirs_ (and count) into the plane; true if
        //  one had an out-of-plane part
        bool projectDirections(const label fiberId, const word& cloudName);

        //- Add chain_ as a fiber, with the rates, history and family
        //  (toPlane: see toPlane_)
        void addChain
        (
            const fiberCore::Vector3& x0,
            const fiberCore::FiberMaterial& m,
            const label fiberId,
            const bool toPlane
        );

        //- Fill order_ by the cell of each fiber's segment 0
        void orderByCell();

        //- Write the fiber state of segment k (fiber f, index i) into its
        //  particle (the hinge angle, output only, at syncs and on the
        //  particle path)
        void writeSegment(const int f, const int i, const int k);

        //- The particle stopped on a boundary face short of its centre c:
        //  relocate it through a cyclic pair, or park it
        void leaveThroughBoundary(fiberSegment& s, const point& c);

        //- Scatter: write segment k (fiber f, index i, start hinge h) into
        //  its particle and move the particle to the segment's centre
        //  (the empty directions D of a 2-D mesh kept); the particle
        fiberSegment& moveSegment
        (
            const Vector<label>& D,
            const int f,
            const int i,
            const int k,
            const int h
        );

        //- Fill planes_ and cellWalk_ (persistent path)
        void makePlanes();

        //- Cell celli's inner box (makePlanes)
        void makeInnerBox(const label celli);

        //- The cell holding point c, by a face-neighbour walk from cell
        //  celli: -1 beyond a boundary face (its plane's next into
        //  exitNext, if given), -2 not found in maxWalk steps
        label walk
        (
            label celli,
            const point& c,
            label* exitNext = nullptr
        ) const;

        //- Point c mapped by transform j of shifts_ (-1: c itself)
        point image(const point& c, const label j) const
        {
            return j < 0 ? c : shifts_[j].map(c);
        }

        //- wrap_: the cell of the image of unwrapped centre c that a walk
        //  found beyond a cyclic face, walked from the cell across it:
        //  c itself first, then each transform in shifts_'s order (as
        //  leaveThroughBoundary takes them); -1 if none; its transform
        //  into img
        label wrapThrough(const point& c, const label across, label& img)
            const;

        //- wrap_: image_ of fiber f's segments from their particles (at
        //  their centres' images after a gather)
        void findImages(const int f);

        //- wrap_: the transform s_img - s_img0 into rel (-1: none);
        //  false if shifts_ has no such transform
        bool relativeImage(const label img, const label img0, label& rel)
            const;

        //- wrap_, gather: segment 0 of fiber f is beyond a cyclic
        //  (image_ >= 0): the chain moved to its image as a gather from
        //  the particles moves it, the others' image_ made relative
        void moveChainToImage(const int f);

        //- The cell holding p (-1: outside the mesh): a walk from hint
        //  (persistent path, hint >= 0) when it ends in a cell, else the
        //  octree (findCell)
        label locate(const point& p, const label hint) const;

        //- Put particle s at c in cell celli, its position a function of
        //  (c, celli) only (persistent path)
        void place(fiberSegment& s, const point& c, const label celli) const;

        //- Prefetch what the walks of the fibers after order position o
        //  read (their state and cells: 3 ahead; boxes: 2; planes: 1), so
        //  that their cache misses overlap the current fiber's work
        void prefetchWalks(const int o) const;

        //- Persistent path: the new cells of fiber f's segment centres
        //  into cell_ (false, nothing changed: a centre beyond a boundary)
        bool walkFiber(const int f);

        //- The particle path for fiber f: track its particles; true if all
        //  are beyond outlets, anyParked if one is beyond another boundary
        bool moveFiber(const Vector<label>& D, const int f, bool& anyParked);

        //- Re-read fiber f (the same segments) from its particles
        void regather
        (
            const int f,
            const scalar E,
            const scalar sigmaU,
            const word& cloudName
        );

        //- Empty the FiberSet and the per-segment arrays
        void clearFibers();

        //- Every particle: gather as at a restart
        void gatherAll
        (
            Cloud<fiberSegment>& cloud,
            const scalar E,
            const scalar sigmaU,
            const label nextFiberId
        );

        //- Scatter: fiber f on the particle path (moved, parked, removed at
        //  outlets: added to removed)
        void moveOrRemove
        (
            const Vector<label>& D,
            const int f,
            std::vector<fiberSegment*>& removed,
            label& nRemoved,
            scalar& lengthOut
        );

        //- Scatter: the outlet exit of fiber f (its N particles from
        //  segment k0 parked on the outlet faces) into exits_
        void recordExit(const int f, const int k0, const int N);


public:

    // Constructors

        //- persistent: dataPath persistent (ignored on a 2-D mesh)
        fiberChainMap(const fvMesh& mesh, const bool persistent = false);

    //- Destructor
    ~fiberChainMap();


    // Member Functions

        //- The 2-D planar mode of a mesh: on with the normal e_k when
        //  exactly one direction k is empty (solutionD()[k] == -1), else
        //  off
        static fiberCore::PlanarMode planarMode(const polyMesh& mesh);

        //- This mesh's planar mode
        const fiberCore::PlanarMode& planar() const
        {
            return planar_;
        }

        //- The first hinge x_0 of a chain of directions dirs and lengths
        //  from the start hinge of its segment ref (the chain the cloud
        //  steps: x_0 = x_ref - sum_{i<ref} l_i p_i, then x_{i+1} = x_i +
        //  l_i p_i, FiberSet::addFiber)
        static fiberCore::Vector3 firstHinge
        (
            const point& startHinge,
            const std::vector<fiberCore::Vector3>& dirs,
            const std::vector<double>& lengths,
            const label ref
        );

        //- Group the particles into fibers (material E, sigmaU; the
        //  diameter is the particles'); nextFiberId: the first unused id
        void gather
        (
            Cloud<fiberSegment>& cloud,
            const scalar E,
            const scalar sigmaU,
            const label nextFiberId
        );

        //- Move the particles to the fibers' segments; returns the number
        //  of fibers removed at outlets (their particles deleted) and adds
        //  their length to lengthOut
        label scatter(Cloud<fiberSegment>& cloud, scalar& lengthOut);

        //- Set the outlets (per patch)
        void setOutlets(const boolList& isOutlet)
        {
            isOutlet_ = isOutlet;
        }

        //- The fibers removed at outlets by the last scatter
        const std::vector<fiberCrossingRecords::outletExit>& exits() const
        {
            return exits_;
        }

        //- The fibers with a segment parked beyond a boundary that is no
        //  outlet (statusBeyondWall), after the last scatter
        const std::vector<label>& parked() const
        {
            return parked_;
        }

        //- The fibers
        fiberCore::FiberSet& fibers()
        {
            return fibers_;
        }

        const fiberCore::FiberSet& fibers() const
        {
            return fibers_;
        }

        //- The step order of the fibers (an index, or f itself after a
        //  split)
        int fiberInOrder(const int o) const
        {
            return int(order_.size()) == fibers_.nFibers() ? order_[o] : o;
        }

        //- Forget the cell order (the fibers were renumbered by a split:
        //  the next scatter moves every particle)
        void forgetOrder()
        {
            order_.clear();
            moveAll_ = true;
        }

        //- Move every stale particle to its segment and write the fibers'
        //  fields into the particles (writes, function objects that read
        //  the cloud); the next gather reads every fiber from them
        void syncParticles();

        //- Fiber f was translated rigidly (the free-surface rule): on the
        //  persistent path its hinges become those a restart rebuilds
        //  from its first (x_{i+1} = x_i + l_i p_i, bit for bit)
        void moved(const int f)
        {
            if (persistent_)
            {
                fibers_.rebuildHinges(f);
            }
        }

        //- The FiberSet persists between steps
        bool persistent() const
        {
            return persistent_;
        }

        //- Data path counters: segment walks, findCell fallbacks, fiber
        //  steps on the particle path, syncs
        label nWalks() const
        {
            return nWalks_;
        }

        label nFallbacks() const
        {
            return nFallbacks_;
        }

        label nParticleSteps() const
        {
            return nParticleSteps_;
        }

        label nSyncs() const
        {
            return nSyncs_;
        }

        //- The cells of fiber f's segments
        labelUList cells(const int f);

        //- Per segment: split family and index in it
        std::vector<label>& family()
        {
            return family_;
        }

        std::vector<label>& familyIndex()
        {
            return familyIndex_;
        }

        //- The periodic transforms, and whether some rotate
        const List<periodicTransform>& shifts() const
        {
            return shifts_;
        }

        bool rotational() const
        {
            return rotational_;
        }

        //- Largest hinge angle of all fibers [rad]
        scalar maxHingeAngle() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
