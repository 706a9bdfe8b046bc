/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberContactManager

Description
    The cloud's contacts: the neighbour list of all segments
    (fiberCore::VerletList, periodic along the axis-aligned cyclic
    translations), the split families, and the loads of one step: the
    contact model's pair loads plus the wall model's, with the friction
    law the contact model was started with.

    Split families: the two new ends of a split touch at the old hinge.
    Both pieces keep the pre-split fiber id as their "family" and their
    segment index in it, and the neighbour search sees them as that one
    fiber, so the pair across the cut stays excluded like the hinge
    neighbours it was; the family ends once every pair that this hides
    (segments of two pieces at most nExcluded apart in the family) is
    farther apart than the contact cut-off, measured between the periodic
    images that the search pairs (fiberCore::familySeparated;
    updateFamilies, before each step's loads).

    The neighbour list is rebuilt on the first step and on the step after
    every write (requestRebuild), as a restart from that write does (the
    pairs are sorted by (i, j), so the summation order is the same for
    any skin and build history). Fibers wrapping through a cyclic face
    change their pairs' images without a rebuild (fiberCore::VerletList).
    With skin auto (contactModel::skinAuto) the skin of each build is the
    cost rule fiberCore::VerletList::optimalSkin for the step's largest
    end displacement dt max(|v|, |v + w x l p|) (the last step's rates),
    within 0.1 a .. min(2 c, what the periodic box allows), c the cut-off.

    Test hook (docs/core-contact.md section 10): the environment variable
    FIBERFOAM_NEIGHBOUR_DUMP="<interval> <directory>" writes, every
    interval-th step, the segments the list saw and the list's pairs
    inside the cut-off, for a brute-force comparison
    (tests/cases/neighbourCheck); FIBERFOAM_NEIGHBOUR_FREEZE=1 never
    rebuilds after the first build (a stale list, for the negative check);
    FIBERFOAM_NEIGHBOUR_NOUNWRAP=1 rebuilds on every wrap, as before wraps
    were taken out (benchmarks/cases/denseShear measures the difference);
    FIBERFOAM_NO_HALO=1 runs a parallel run without halo segments (the
    pairs across processors missed: tests/cases/parallelContact's
    negative check).

SourceFiles
    fiberContactManager.C

\*---------------------------------------------------------------------------*/

#ifndef fiberContactManager_H
#define fiberContactManager_H

#include "periodicShifts.H"
#include "fiberHalo.H"
#include "neighbour/VerletList.H"
#include "chain/SegmentLoads.H"
#include "state/FiberSet.H"
#include <memory>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class contactModel;
class frictionModel;
class wallModel;

/*---------------------------------------------------------------------------*\
                     Class fiberContactManager Declaration
\*---------------------------------------------------------------------------*/

class fiberContactManager
{
    // Private data

        const word cloudName_;

        contactModel& contact_;
        frictionModel& friction_;
        wallModel& wall_;

        //- Neighbour list (null: contacts off, or an empty cloud)
        std::unique_ptr<fiberCore::VerletList> verlet_;

        //- Loads of the last step
        fiberCore::SegmentLoads loads_;

        //- Workspace: the segments the neighbour search sees (own and
        //  halo, in the order of their global keys (fiber id, segment
        //  index)), their neighbour-search ids and rates
        std::vector<fiberCore::Segment> segments_;
        std::vector<fiberCore::SegmentId> ids_;
        std::vector<fiberCore::Vector3> v_;
        std::vector<fiberCore::Vector3> w_;

        //- Per entry of segments_: the FiberSet index of an own segment,
        //  or nOwn + the index of a halo segment
        std::vector<int> source_;

        //- Workspace: the own segments in FiberSet order, their global
        //  keys and neighbour-search ids
        std::vector<fiberCore::Segment> own_;
        std::vector<fiberCore::SegmentId> ownKeys_;
        std::vector<fiberCore::SegmentId> ownIds_;

        //- segments_ is the FiberSet's order (no halo, keys ascending)
        bool inOrder_;

        //- Test hook FIBERFOAM_NO_HALO=1: a parallel run without halo (the
        //  pairs across processors missed, to show that the test sees it)
        bool noHalo_;

        //- Parallel: the halo (docs/parallel.md, stage 3), the pairs with
        //  an own segment, the loads in the order of segments_
        fiberHalo halo_;
        std::vector<fiberCore::NeighbourPair> ownPairs_;
        fiberCore::SegmentLoads mergedLoads_;

        //- Parallel: active pairs with segments of two processors (counted
        //  on the processor of the smaller key) summed over the steps
        //  since the last report, and those steps
        label nCross_;
        label nCrossSteps_;

        //- The global fiber ids of the last step's largest pair
        label largestFiber_[2];

        //- Segment pairs inside the cut-off, the fiber pairs they join, and
        //  wall contacts of the last step
        label nContacts_;
        label nFiberContacts_;
        label nWallContacts_;

        //- Workspace: the fiber pairs of the active segment pairs
        std::vector<std::pair<int, int>> fiberPairs_;

        //- The largest pair load of the run so far, and the last reported
        scalar maxLoad_;
        scalar reportedLoad_;

        //- Per segment: the family it joins if its fiber is cut now
        std::vector<label> joinFamily_;
        std::vector<label> joinIndex_;

        //- The neighbour search's periodic box and same-fiber exclusion
        //  (the family test measures what the search hides)
        fiberCore::PeriodicBox box_;
        int nExcluded_;

        //- Axis cut-off distance, largest radius and segment length at the
        //  start (skin auto's bounds)
        scalar cutoff_;
        scalar aMax_;
        scalar lMax_;

        //- Steps with loads so far, and the test hook's dump interval (0:
        //  off) and directory
        label nSteps_;
        label dumpInterval_;
        std::string dumpDir_;

        //- The list's reference follows the fitted linear flow (default;
        //  FIBERFOAM_NEIGHBOUR_NOAFFINE=1: the plain displacement test),
        //  the last call's dt (the time since it) and the fitted flow
        bool affine_;
        scalar lastDt_;
        fiberCore::VerletList::LinearFlow flow_;


    // Private Member Functions

        //- The periodic box of the cyclic translations (axis-aligned only)
        fiberCore::PeriodicBox periodicBox
        (
            const UList<periodicTransform>& shifts,
            const bool rotational
        ) const;

        //- skin auto: the rule's skin for this step's dt
        scalar autoSkin(const fiberCore::FiberSet& fibers, const scalar dt)
            const;

        //- Log the contact law and the neighbour list of the start
        void logStart
        (
            const label nEx,
            const scalar lRef,
            const scalar etaRef
        ) const;

        //- Read the test hooks' environment variables
        void readTestHooks();

        //- Test hook: write the segments and the pairs inside the cut-off
        void dumpNeighbours(const bool rebuilt) const;

        //- The segments the neighbour search sees: the own ones and, in a
        //  parallel run, the halo, sorted by global key
        void collectSegments
        (
            const fiberCore::FiberSet& fibers,
            const std::vector<label>& family,
            const std::vector<label>& familyIndex
        );

        //- The pair loads of segments_ into loads_ (FiberSet order), the
        //  largest pair's indices into the FiberSet's
        void keepOwnLoads(const fiberCore::FiberSet& fibers);

        //- The counts of the last step's active pairs
        void countPairs(const std::vector<fiberCore::NeighbourPair>& pairs);

        //- Parallel: the start's bounds over all processors
        void reduceBounds
        (
            scalar& aMax,
            scalar& lMax,
            scalar& lMin,
            scalar& LMax
        ) const;


public:

    // Constructors

        fiberContactManager
        (
            const word& cloudName,
            contactModel& contact,
            frictionModel& friction,
            wallModel& wall
        );

        //- Destructor
        ~fiberContactManager();


    // Member Functions

        //- Start the contact model and the neighbour list for these fibers
        //  (lRef: the reference segment length, set here when 0; LRef: the
        //  reference fiber length for the force scale, set here when 0;
        //  etaRef: the flow's reference dynamic viscosity)
        void start
        (
            const fiberCore::FiberSet& fibers,
            scalar& lRef,
            scalar& LRef,
            const scalar etaRef,
            const UList<periodicTransform>& shifts,
            const bool rotational
        );

        //- Contacts are searched
        bool active() const
        {
            return bool(verlet_);
        }

        //- End the split families whose cut ends have separated
        void updateFamilies
        (
            const fiberCore::FiberSet& fibers,
            std::vector<label>& family,
            std::vector<label>& familyIndex
        ) const;

        //- The contact and wall loads of the current geometry, for a step
        //  dt (implicit contacts: their response to the step's rates)
        void computeLoads
        (
            const fiberCore::FiberSet& fibers,
            const std::vector<label>& family,
            const std::vector<label>& familyIndex,
            const scalar dt
        );

        //- The loads for the stepper (null: contacts off)
        const fiberCore::SegmentLoads* loads() const
        {
            return verlet_ ? &loads_ : nullptr;
        }

        //- Before a breakage check: the family each segment joins if cut
        void beforeBreakage
        (
            const fiberCore::FiberSet& fibers,
            const std::vector<label>& family,
            const std::vector<label>& familyIndex
        );

        //- After the cuts: the pieces (fibers with ids >= firstNewId) join
        //  their pre-split fiber's family
        void joinFamilies
        (
            const fiberCore::FiberSet& fibers,
            const long firstNewId,
            std::vector<label>& family,
            std::vector<label>& familyIndex
        ) const;

        //- Log the largest pair load of the run when it exceeds the last
        //  logged one by 25 %: the load, in Aev and eta gdotRef L^2, the
        //  overlap it holds (the deepest pair overlap) and its fibers
        void reportLargest
        (
            const fiberCore::FiberSet& fibers,
            const scalar time
        );

        //- Rebuild the neighbour list on the next step (a parallel run
        //  logs the pairs across processors since the last call)
        void requestRebuild();

        //- Segment pairs inside the contact cut-off (last step)
        label nContacts() const
        {
            return nContacts_;
        }

        //- Distinct fiber pairs those join (last step; split families
        //  count as their pre-split fiber)
        label nFiberContacts() const
        {
            return nFiberContacts_;
        }

        label nWallContacts() const
        {
            return nWallContacts_;
        }

        //- Neighbour-list builds so far (-1: no list)
        label nBuilds() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
