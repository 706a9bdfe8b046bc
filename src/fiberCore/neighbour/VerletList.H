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
    requestRebuild(). A segment wrapped through a periodic face jumps by a
    box length, which triggers the rebuild its new image shift needs.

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

    //- Force a rebuild at the next update
    void requestRebuild()
    {
        valid_ = false;
    }

    //- Candidate pairs (within cutoff + skin at the last build)
    const std::vector<NeighbourPair>& pairs() const
    {
        return pairs_;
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

private:

    double cutoff_;
    double skin_;
    CellList cells_;
    bool valid_ = false;
    int nBuilds_ = 0;
    std::vector<NeighbourPair> pairs_;
    std::vector<Vector3> ref0_;
    std::vector<Vector3> ref1_;
    std::vector<SegmentId> refIds_;
};

} // End namespace fiberCore

#endif
