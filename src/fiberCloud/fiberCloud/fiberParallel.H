/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::fiberParallel

Description
    The cloud's parallel run on OpenFOAM's decomposition (docs/parallel.md).
    Each fiber is solved by one processor exactly as in serial; fibers
    across processor cuts (on the persistent data path of a 3-D mesh) are
    fiberStraddle's (fiberStraddle.H). Whatever is not built stops the run
    with a FatalError naming the fiber, the processors and the time:
      - a fiber with segments on more than one processor at the start on
        the particle path (a 2-D mesh, dataPath particles) or with the live
        provider, checked once (start);
      - a segment whose tracking reaches a processor face in scatter (it
        would enter the neighbour's cells: checkProcessorFace);
      - a flow sample of a fiber outside its processor's flow mesh
        (stepFiber: beyond a processor face, or outside the domain);
      - crossing planes (the records need the fibers' centres on one
        processor), and with contacts (halo segments, fiberHalo.H):
        breakage, wallPatches, a wall patch on more than one processor
        with wallPlanes, a cyclic pair cut by the decomposition: at the
        start.
    Everything else is made global here: the progress counts (sums and
    maxima over processors), the fiber ids of breakage (globalIndex
    offsets, so ids stay unique), the records written by the master
    (orientations, outlet exits, breakage cuts: gathered), the adaptive
    time step (the minimum over processors).

    In a serial run every function is the identity (nothing is
    exchanged, nothing changes: bit for bit as before).

    Hooks: the calls in fiberCloud.C and fiberChainMap.C marked
    "parallel hook (fiberParallel.H)".

SourceFiles
    fiberParallel.C

\*---------------------------------------------------------------------------*/

#ifndef fiberParallel_H
#define fiberParallel_H

#include "Cloud.H"
#include "fiberSegment.H"
#include "fiberProgressLog.H"
#include "fiberCrossingRecords.H"
#include "state/FiberSet.H"
#include "breakage/HingeBreakage.H"
#include "integrate/FiberStepper.H"
#include <vector>

namespace Foam
{
class flowProviderModel;

namespace fiberParallel
{

//- Start of a dynamic cloud (before the first gather): in a parallel run
//  stop (FatalIOError on the cloud's properties) for what does not run in
//  parallel yet, and for a fiber on several processors unless across (the
//  persistent data path: fiberStraddle.H); log the decomposition. Returns
//  the next fiber id over all processors
label start
(
    const Cloud<fiberSegment>& cloud,
    const dictionary& properties,
    const bool contacts,
    const label nextFiberId,
    const bool across
);

//- Before the flow provider is built: a decomposed frozen flow case is
//  read by parts, checked to be decomposed like the fiber case; an
//  undecomposed one is read whole by every processor (flowCaseParts.H)
void checkFlowCase(const dictionary& properties, const fvMesh& mesh);

//- Scatter: a segment s that stopped on a boundary face short of its
//  centre c. On a processor face: stop (a particle tracked into the
//  neighbour's cells: the particle path of a 2-D mesh, or a processorCyclic;
//  on the persistent path fiberStraddle moves fibers across processor cuts
//  without tracking their particles)
void checkProcessorFace
(
    const fiberSegment& s,
    const polyMesh& mesh,
    const point& c
);

//- The core's step of fiber f (stepper.stepFiber); in a parallel run
//  stop if its flow samples left the processor's flow mesh (the
//  provider's outside counter went up)
fiberCore::SolveStatus stepFiber
(
    fiberCore::FiberStepper& stepper,
    fiberCore::FiberSet& all,
    const int f,
    const fiberCore::FlowField& flow,
    const scalar t0,
    const scalar dt,
    const fiberCore::SegmentLoads* loads,
    const flowProviderModel& provider
);

//- The progress counts over all processors
void reduceCounts(fiberProgressLog::counts& c);

//- Contacts with wallPlanes in a parallel run: stop if a processor without
//  faces of a wall patch has cells within reach (the longest fiber plus
//  the contact cut-off) of that patch (its planes are built from its own
//  faces only); the patches were recorded at start
void checkWallReach(const word& cloudName, const scalar reach);

//- With contacts: the period along axis k from the extreme coordinates of
//  the translational cyclic patches' points (-1: none), recorded at start
//  (serial too): the same number in serial and in any decomposition,
//  where a cyclic's separation vector (from face centres) may differ in
//  the last digits between the processors' parts of the patch
scalar periodicSpan(const direction k);

//- The fibers of all processors on the master, in id order (the
//  records it writes); serial: the local set
const fiberCore::FiberSet& gathered(const fiberCore::FiberSet& local);

//- The outlet exits of all processors on the master; serial: local
const std::vector<fiberCrossingRecords::outletExit>& gatheredExits
(
    const std::vector<fiberCrossingRecords::outletExit>& local
);

//- After a breakage check that gave the new pieces ids firstNew..
//  all.nextId - 1: ids made unique over processors (globalIndex offsets
//  in processor order), all.nextId the global next id, the cuts gathered
//  on the master (renumbered). Returns the number of cuts of all
//  processors (nCuts: this one's); serial: nothing changes
label afterBreakage
(
    fiberCore::FiberSet& all,
    const long firstNew,
    const label nCuts,
    std::vector<fiberCore::HingeCut>& cuts
);

//- A label summed over processors (serial: itself)
label sum(const label n);

//- The smallest of a value over processors (serial: itself)
scalar minimum(const scalar x);

} // End namespace fiberParallel
} // End namespace Foam

#endif

// ************************************************************************* //
