/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Function
    fiberCore::familySeparated

Description
    When a split family may end (docs/openfoam-layer.md "Breakage and the
    touching ends of a split").

    The pieces of a split fiber keep the parent's identity for the
    neighbour search: SegmentId (family, familyIndex), familyIndex the
    segment's index in the pre-split fiber. The search then skips every
    pair of segments of two pieces whose family indices differ by at most
    nExcluded, as it skipped them before the split (the cut pair, whose
    ends coincide, and with nExcluded >= 2 also the pairs two or more
    apart across the cut). When the family ends those pairs start to
    interact; they must then all be beyond the contact cut-off, so that
    the force switches on continuously at F(h_c) = 0.

    familySeparated is true when every such hidden pair is farther apart
    than cutoff, the distance taken between the periodic images that the
    neighbour search itself pairs (PeriodicBox::minimumImageShift of the
    centres' separation, as CellList does): a fiber cut across a periodic
    face has its pieces rebuilt in different images (each from its own
    first particle), a whole box length apart in unwrapped coordinates,
    while the neighbour search sees their new ends touching.

    A piece's family indices are contiguous: firstIndex[m] + i for its
    segment i.

Usage
    std::vector<int> members{f0, f1}, first{0, 3};
    if (familySeparated(fibers, members, first, nExcluded, cutoff, box))
    {
        // the members take their own ids
    }

SourceFiles
    SplitFamily.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_SplitFamily_H
#define fiberCore_SplitFamily_H

#include "neighbour/NeighbourPair.H"
#include "state/FiberSet.H"

#include <vector>

namespace fiberCore
{

//- True when no pair hidden by the family's exclusion (segments of two
//  different members with |family index difference| <= nExcluded) has
//  its axes closer than cutoff (minimum image in box). members: fiber
//  indices in fibers; firstIndex: the family index of each member's first
//  segment. A family of one member is separated.
bool familySeparated
(
    const FiberSet& fibers,
    const std::vector<int>& members,
    const std::vector<int>& firstIndex,
    int nExcluded,
    double cutoff,
    const PeriodicBox& box
);

//- The smallest axis distance of those hidden pairs (a large value if
//  there is none)
double familyHiddenDistance
(
    const FiberSet& fibers,
    const std::vector<int>& members,
    const std::vector<int>& firstIndex,
    int nExcluded,
    const PeriodicBox& box
);

} // End namespace fiberCore

#endif
