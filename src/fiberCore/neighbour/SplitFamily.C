/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "neighbour/SplitFamily.H"
#include "geometry/ClosestPoints.H"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace
{

//- Smallest hidden-pair axis distance; stops early below stopBelow
double hiddenDistance
(
    const fiberCore::FiberSet& fibers,
    const std::vector<int>& members,
    const std::vector<int>& firstIndex,
    const int nExcluded,
    const fiberCore::PeriodicBox& box,
    const double stopBelow
)
{
    using namespace fiberCore;
    if (members.size() != firstIndex.size())
    {
        throw std::invalid_argument
        (
            "familySeparated: one first family index per member"
        );
    }
    const bool periodic = box.periodic[0] || box.periodic[1] || box.periodic[2];
    double dMin = std::numeric_limits<double>::max();
    for (std::size_t m0 = 0; m0 < members.size(); ++m0)
    {
        for (std::size_t n0 = m0 + 1; n0 < members.size(); ++n0)
        {
            // A: the piece earlier in the family (the first segment of a
            // hidden pair is the one of the lower family index)
            const bool swap = firstIndex[n0] < firstIndex[m0];
            const std::size_t m = swap ? n0 : m0;
            const std::size_t n = swap ? m0 : n0;
            const int f = members[m];
            const int g = members[n];
            const int Nf = fibers.nSegments(f);
            const int Ng = fibers.nSegments(g);
            for (int i = 0; i < Nf; ++i)
            {
                // Segments j of g with |first_g + j - (first_f + i)| <= nEx
                const int idx = firstIndex[m] + i - firstIndex[n];
                const int jLo = std::max(0, idx - nExcluded);
                const int jHi = std::min(Ng - 1, idx + nExcluded);
                if (jLo > jHi)
                {
                    continue;
                }
                const Segment A = fibers.segment(f, fibers.segBegin(f) + i);
                for (int j = jLo; j <= jHi; ++j)
                {
                    Segment B = fibers.segment(g, fibers.segBegin(g) + j);
                    if (periodic)
                    {
                        // The image the neighbour search pairs (CellList:
                        // minimum image of the centres' separation)
                        B.x0 += box.minimumImageShift
                        (
                            (B.x0 + 0.5*B.l*B.p) - (A.x0 + 0.5*A.l*A.p)
                        );
                    }
                    dMin = std::min(dMin, closestPoints(A, B).G.norm());
                    if (dMin < stopBelow)
                    {
                        return dMin;
                    }
                }
            }
        }
    }
    return dMin;
}

} // End anonymous namespace


bool fiberCore::familySeparated
(
    const FiberSet& fibers,
    const std::vector<int>& members,
    const std::vector<int>& firstIndex,
    const int nExcluded,
    const double cutoff,
    const PeriodicBox& box
)
{
    return !(hiddenDistance(fibers, members, firstIndex, nExcluded, box, cutoff)
        < cutoff);
}


double fiberCore::familyHiddenDistance
(
    const FiberSet& fibers,
    const std::vector<int>& members,
    const std::vector<int>& firstIndex,
    const int nExcluded,
    const PeriodicBox& box
)
{
    return hiddenDistance(fibers, members, firstIndex, nExcluded, box, -1.0);
}
