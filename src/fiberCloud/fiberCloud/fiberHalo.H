/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberHalo

Description
    Halo segments for contacts across processors (docs/parallel.md, stage
    3). Each step every processor sends every other processor the copies of
    its own segments (those of the fibers it solves, proxies included) that
    may touch that processor's own segments: a segment is sent when its
    axis box grown by the range meets the other processor's own-segment box
    (the box of all its segments' ends) under some periodic image. Any
    segment within range of an own segment of q is then in q's halo:
    its axis has a point within range of the axis of that segment, which
    lies in q's box.

    A halo record holds what the contact law and its implicit response
    need, as the owner has it: start hinge, direction, length, radius, the
    last step's rates v, w (14 doubles), the global key (fiber id, segment
    index) and the neighbour search's id (split family and index), 4
    labels: 128 bytes. Nothing is sent back: both processors of a pair
    evaluate it with the same inputs, and each keeps the loads of its own
    segment.

    Exchange: one gather-scatter of the boxes (6 doubles a processor) and
    one PstreamBuffers exchange with every other processor.

SourceFiles
    fiberHalo.C

\*---------------------------------------------------------------------------*/

#ifndef fiberHalo_H
#define fiberHalo_H

#include "neighbour/NeighbourPair.H"
#include "label.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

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


public:

    // Constructors

        fiberHalo();


    // Member Functions

        //- Exchange: send the own segments (keys: global (fiber id, index);
        //  ids: the neighbour search's; v, w: the last step's rates, or
        //  empty) that come within range of another processor's own
        //  segments, and receive theirs
        void exchange
        (
            const std::vector<fiberCore::Segment>& segments,
            const std::vector<fiberCore::SegmentId>& keys,
            const std::vector<fiberCore::SegmentId>& ids,
            const std::vector<fiberCore::Vector3>& v,
            const std::vector<fiberCore::Vector3>& w,
            const double range,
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
