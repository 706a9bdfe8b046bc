/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberHalo

Description
    Halo segments for contacts across processors (docs/parallel.md, stage
    3). Each step every processor sends every other processor q the copies
    of its own segments (those of the fibers it solves, proxies included)
    that may come within range of q's own segments:
      1. the boxes of every processor's own segments are gathered; each
         processor lists its segments whose axis box grown by the range
         meets q's box (under any periodic image), and sends q the cells
         of their centres in a grid of edge lMax + range;
      2. q's segments that meet this processor's box and whose centre
         cell is one of those cells or next to one come back.
    A pair of axes within range has centres within lMax + range on each
    axis, so in the same or adjacent cells; its segment of q meets this
    processor's box and its segment here q's box: every such pair is
    found, on both processors. Periodic axes have a whole number of
    cells, wrapped.

    A halo record holds what the contact law and its implicit response
    need, as the owner has it: start hinge, direction, length, radius, the
    last step's rates v, w (14 doubles), the global key (fiber id, segment
    index) and the neighbour search's id (split family and index), 4
    labels: 128 bytes. Nothing is sent back: both processors of a pair
    evaluate it with the same inputs, and each keeps the loads of its own
    segment.

    Exchange: a gather-scatter of the boxes (6 doubles a processor), and
    two PstreamBuffers exchanges with every other processor (the cells,
    8 bytes each, then the records).

SourceFiles
    fiberHalo.C

\*---------------------------------------------------------------------------*/

#ifndef fiberHalo_H
#define fiberHalo_H

#include "neighbour/NeighbourPair.H"
#include "labelList.H"
#include "FixedList.H"
#include "scalar.H"
#include <cstdint>
#include <unordered_set>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class PstreamBuffers;

/*---------------------------------------------------------------------------*\
                          Class fiberHalo Declaration
\*---------------------------------------------------------------------------*/

class fiberHalo
{
    // Private data

        //- The halo of the last exchange
        std::vector<fiberCore::Segment> segments_;
        std::vector<fiberCore::SegmentId> keys_;
        std::vector<fiberCore::SegmentId> ids_;
        std::vector<fiberCore::Vector3> v_;
        std::vector<fiberCore::Vector3> w_;

        //- Segment copies sent, summed over the exchanges, and exchanges
        label nSent_;
        label nExchanges_;

        //- The search grid: cells per periodic axis (0: not periodic) and
        //  the cell edges
        int n_[3];
        double h_[3];


    // Private Member Functions

        //- A cell of the grid, 21 bits an axis
        typedef std::uint64_t cellKey;

        //- The grid for cells of edge at least cell
        void setGrid(const double cell, const fiberCore::PeriodicBox& box);

        //- The cell holding point c
        cellKey cellOf(const fiberCore::Vector3& c) const;

        //- The cells in or next to the given ones (keys in 32-bit halves)
        std::unordered_set<cellKey> dilate(const labelList& cells) const;

        //- Every processor's own-segment box (lo, hi; empty: lo > hi)
        List<FixedList<scalar, 6>> gatherBoxes
        (
            const std::vector<fiberCore::Segment>& segments
        ) const;

        //- The segments whose axis box grown by range meets box b, under
        //  any periodic image
        static labelList nearBox
        (
            const std::vector<fiberCore::Segment>& segments,
            const FixedList<scalar, 6>& b,
            const double range,
            const fiberCore::PeriodicBox& box
        );

        //- Send lists[q] to each other processor q, receive into lists[p]
        void allToAll(List<labelList>& lists) const;

        //- Pack the listed segments for processor proci
        void pack
        (
            PstreamBuffers& pb,
            const label proci,
            const labelList& send,
            const std::vector<fiberCore::Segment>& segments,
            const std::vector<fiberCore::SegmentId>& keys,
            const std::vector<fiberCore::SegmentId>& ids,
            const std::vector<fiberCore::Vector3>& v,
            const std::vector<fiberCore::Vector3>& w
        );

        //- The halo from the other processors' records
        void unpack(PstreamBuffers& pb);


public:

    // Constructors

        fiberHalo();


    // Member Functions

        //- Exchange: send the own segments (keys: global (fiber id, index);
        //  ids: the neighbour search's; v, w: the last step's rates, or
        //  empty) that come within range (axis distance) of another
        //  processor's own segments, and receive theirs; lMax: the longest
        //  segment of all processors
        void exchange
        (
            const std::vector<fiberCore::Segment>& segments,
            const std::vector<fiberCore::SegmentId>& keys,
            const std::vector<fiberCore::SegmentId>& ids,
            const std::vector<fiberCore::Vector3>& v,
            const std::vector<fiberCore::Vector3>& w,
            const double range,
            const double lMax,
            const fiberCore::PeriodicBox& box
        );

        //- The halo segments of the last exchange and their data
        const std::vector<fiberCore::Segment>& segments() const
        {
            return segments_;
        }
        const std::vector<fiberCore::SegmentId>& keys() const
        {
            return keys_;
        }
        const std::vector<fiberCore::SegmentId>& ids() const
        {
            return ids_;
        }
        const std::vector<fiberCore::Vector3>& v() const
        {
            return v_;
        }
        const std::vector<fiberCore::Vector3>& w() const
        {
            return w_;
        }

        //- Segment copies this processor sent so far, and exchanges
        label nSent() const
        {
            return nSent_;
        }
        label nExchanges() const
        {
            return nExchanges_;
        }

        //- Zero the counts
        void resetCounts()
        {
            nSent_ = 0;
            nExchanges_ = 0;
        }

        //- Bytes of one halo record
        static label recordBytes()
        {
            return 14*sizeof(double) + 4*sizeof(label);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
