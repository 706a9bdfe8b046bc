/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "neighbour/VerletList.H"
#include "geometry/ClosestPoints.H"

#include <algorithm>
#include <stdexcept>

fiberCore::VerletList::VerletList
(
    double cutoff,
    double skin,
    const PeriodicBox& box,
    int nExcluded
)
:
    cutoff_(cutoff),
    skin_(skin),
    cells_(cutoff + skin, box, nExcluded)
{
    if (!(cutoff > 0.0) || !(skin > 0.0))
    {
        throw std::invalid_argument("VerletList: cutoff and skin must be > 0");
    }
}


bool fiberCore::VerletList::update
(
    const std::vector<Segment>& segments,
    const std::vector<SegmentId>& ids
)
{
    const std::size_t N = segments.size();
    bool rebuild = !valid_ || N != ref0_.size() || ids.size() != N;

    // Largest end-point displacement since the build, squared
    const double limit2 = 0.25*skin_*skin_;
    for (std::size_t k = 0; k < N && !rebuild; ++k)
    {
        rebuild =
            (segments[k].x0 - ref0_[k]).squaredNorm() > limit2
         || (segments[k].end() - ref1_[k]).squaredNorm() > limit2
         || ids[k].fiber != refIds_[k].fiber
         || ids[k].index != refIds_[k].index;
    }
    if (!rebuild)
    {
        return false;
    }

    cells_.findPairs(segments, ids, pairs_);
    // In index order, not the cells' order: the contact loads are summed
    // in list order, and a list built at another moment (a restart builds
    // its own) must sum the same pairs in the same order, to the bit
    std::sort
    (
        pairs_.begin(),
        pairs_.end(),
        [](const NeighbourPair& a, const NeighbourPair& b)
        {
            return a.i < b.i || (a.i == b.i && a.j < b.j);
        }
    );
    ref0_.resize(N);
    ref1_.resize(N);
    for (std::size_t k = 0; k < N; ++k)
    {
        ref0_[k] = segments[k].x0;
        ref1_[k] = segments[k].end();
    }
    refIds_ = ids;
    valid_ = true;
    ++nBuilds_;
    return true;
}


void fiberCore::VerletList::contactPairs
(
    const std::vector<Segment>& segments,
    std::vector<NeighbourPair>& out
) const
{
    out.clear();
    const double cut2 = cutoff_*cutoff_;
    for (const NeighbourPair& pr : pairs_)
    {
        Segment B = segments[pr.j];
        B.x0 += pr.shift;
        if (closestPoints(segments[pr.i], B).G.squaredNorm() < cut2)
        {
            out.push_back(pr);
        }
    }
}
