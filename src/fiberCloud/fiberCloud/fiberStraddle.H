/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberStraddle

Description
    Fibers across processor boundaries (docs/parallel.md, stage 2), on the
    persistent data path (a 3-D mesh) of a parallel run.

    The owner of a fiber is the processor that holds its segment 0 at a
    full gather (the start, and the gather after each sync). It holds the
    whole fiber in its FiberSet, samples the flow itself (a frozen or
    timeSeries flow case is read whole by every processor) and solves it
    exactly as a serial run does. The particles of the fiber's other
    processors are only its view:
      - exchange (full gather): every processor sends the segments of the
        fibers whose segment 0 it does not hold (guests, their particles
        stay in its cloud, stale) to the others; the owner makes proxies of
        them (fiberSegment copies not in the cloud) and gathers the chain
        from its own particles and the proxies, as the serial gather does.
      - resolve (each scatter): the centres of the fibers with proxies or
        with a centre outside this processor's cells are located, here or,
        by one exchange, on the other processors. A fiber with a centre
        held by another processor is distributed: it keeps its state in
        the FiberSet, its particles stale (as a fiber inside the mesh on
        the serial persistent path); the holder of each centre is
        remembered. Any other fiber returns to the serial particle path.
      - sync (writes, after removals and splits): the particles of the
        distributed fibers are made anew on the processors that hold their
        centres (from the owner's state: fields and position as the serial
        sync writes them); the guests are deleted. The next gather is a
        full one (exchange again): a restart from a write gathers the same
        FiberSet.
    Stops (FatalError, naming the fiber): a distributed fiber with a centre
    in no processor's cells (it meets a cyclic, wall or outlet patch while
    across processors: not built), or with a parked segment; a rotational
    cyclic mesh with a fiber across processors; segments of a fiber whose
    segment 0 no processor holds.

    Exchanges: PstreamBuffers with every other processor (the guests at
    full gathers; the centres outside the local cells, and their answers,
    each scatter; the particles at syncs). The volume is that of the
    fibers across processors only.

SourceFiles
    fiberStraddle.C

\*---------------------------------------------------------------------------*/

#ifndef fiberStraddle_H
#define fiberStraddle_H

#include "Cloud.H"
#include "fiberSegment.H"
#include <memory>
#include <unordered_map>
#include <vector>

namespace Foam
{

class fiberChainMap;

/*---------------------------------------------------------------------------*\
                        Class fiberStraddle Declaration
\*---------------------------------------------------------------------------*/

class fiberStraddle
{
    // Private data

        fiberChainMap& map_;

        //- The cloud of the last gather
        Cloud<fiberSegment>* cloud_;

        //- The proxies of the owner's remote segments (not in the cloud),
        //  with the processor and cell that held each at the gather
        std::vector<std::unique_ptr<fiberSegment>> proxies_;
        std::unordered_map<const fiberSegment*, std::pair<label, label>>
            proxyHolder_;

        //- This processor's particles of fibers owned elsewhere (stale
        //  between a gather and the next sync)
        std::vector<fiberSegment*> guests_;

        //- Per segment of the FiberSet: its particle is a proxy
        std::vector<char> isProxy_;

        //- Per segment: the processor and cell holding its centre (-1: the
        //  fiber is not distributed)
        std::vector<label> holderProc_;
        std::vector<label> holderCell_;

        //- The fibers deferred to resolve in this scatter
        std::vector<int> deferred_;

        //- Fibers across processors at the last gather (this processor)
        label nOwned_;


    // Private Member Functions

        //- The centre of segment i of fiber f
        point centre(const int f, const int i) const;

        //- Make a proxy of a received record (at i) from the particle s0
        fiberSegment* makeProxy
        (
            const fiberSegment& s0,
            const scalarList& buf,
            label& i,
            label& cell
        );

        //- Locate the centres of the deferred fibers (here and on the
        //  others): fills holderProc_, holderCell_ for them (-2: nowhere)
        void locateDeferred();

        //- Stop: distributed fiber f has segment i nowhere
        void stopNowhere(const int f, const int i) const;


public:

    // Constructors

        explicit fiberStraddle(fiberChainMap& map);

        ~fiberStraddle();


    // Member Functions

        //- Full gather, after the particles were sorted (the map's
        //  byFiber_): send the guests, add the proxies of this
        //  processor's fibers
        void exchange(Cloud<fiberSegment>& cloud);

        //- After the full gather built the FiberSet
        void afterGather();

        //- Fiber f has a segment whose particle is on another processor
        bool remote(const int f) const;

        //- Scatter: fiber f waits for resolve
        void defer(const int f)
        {
            deferred_.push_back(f);
        }

        //- Scatter, after its loop (every processor): the deferred fibers
        //  located; the distributed ones keep their state, the others are
        //  returned for the particle path
        std::vector<int> resolve();

        //- A condition true on any processor (every processor calls it)
        static bool any(const bool b);

        //- Sync: the particles of the distributed fibers made on the
        //  processors holding them, the guests deleted (every processor)
        void sync();
};


} // End namespace Foam

#endif

// ************************************************************************* //
