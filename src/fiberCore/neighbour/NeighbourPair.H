/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::NeighbourPair, fiberCore::SegmentId, fiberCore::PeriodicBox

Description
    What the neighbour search hands to the contact code (docs/model.md
    "Neighbour search"):
    - NeighbourPair: global segment indices i < j and the periodic image
      shift: the contact is between segment i and segment j translated by
      shift (zero without periodicity).
    - SegmentId: fiber index and index within the fiber of a segment.
      Pairs of the same fiber with |index difference| <= nExcluded are
      skipped: nExcluded = 1 (default) skips the segment itself and its two
      hinge neighbours, which touch at their common hinge by construction.
      Use 2 or more when l < (2 + hCut) a, where segments i and i + 2 of a
      straight fiber are already closer than the cut-off.
    - PeriodicBox: box lengths per axis and which axes are periodic. A
      periodic axis needs length > 2 (l_max + range), so that only the
      minimum image can touch (checked; std::invalid_argument otherwise).

Usage
    PeriodicBox box{Vector3(Lx, Ly, Lz), {true, false, true}};
    Segment Bj = segments[pair.j]; Bj.x0 += pair.shift;

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_NeighbourPair_H
#define fiberCore_NeighbourPair_H

#include "geometry/Segment.H"

#include <array>
#include <cmath>
#include <cstdlib>

namespace fiberCore
{

struct NeighbourPair
{
    //- Global index of the first segment (i < j)
    int i;

    //- Global index of the second segment
    int j;

    //- Translation of segment j to its image next to segment i [m]
    Vector3 shift;
};


struct SegmentId
{
    //- Fiber index
    int fiber;

    //- Index of the segment within its fiber
    int index;
};


//- True when the pair is skipped: same fiber, |index difference| <= nExcluded
inline bool excludedPair(const SegmentId& a, const SegmentId& b, int nExcluded)
{
    return a.fiber == b.fiber && std::abs(a.index - b.index) <= nExcluded;
}


struct PeriodicBox
{
    //- Box length per axis [m] (read only on periodic axes)
    Vector3 length = Vector3::Zero();

    //- Which axes are periodic
    std::array<bool, 3> periodic = {{false, false, false}};

    //- Shift that brings the separation d to its minimum image
    Vector3 minimumImageShift(const Vector3& d) const
    {
        Vector3 s = Vector3::Zero();
        for (int k = 0; k < 3; ++k)
        {
            if (periodic[k])
            {
                s[k] = -length[k]*std::round(d[k]/length[k]);
            }
        }
        return s;
    }
};

} // End namespace fiberCore

#endif
