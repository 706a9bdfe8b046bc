/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "neighbour/VerletList.H"
#include "geometry/ClosestPoints.H"

#include <algorithm>
#include <cmath>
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
    nextSkin_(skin),
    box_(box),
    cells_(cutoff + skin, box, nExcluded)
{
    if (!(cutoff > 0.0) || !(skin > 0.0))
    {
        throw std::invalid_argument("VerletList: cutoff and skin must be > 0");
    }
}


void fiberCore::VerletList::setSkin(double skin)
{
    if (!(skin > 0.0))
    {
        throw std::invalid_argument("VerletList: skin must be > 0");
    }
    nextSkin_ = skin;
}


double fiberCore::VerletList::optimalSkin
(
    double cutoff,
    double l,
    double displacementPerStep,
    double beta,
    double sMin,
    double sMax
)
{
    const double pi = 3.14159265358979323846;
    auto V = [&](double r)
    {
        return (4.0*pi/3.0)*r*r*r + 2.0*pi*l*r*r + 0.5*pi*l*l*r;
    };
    auto dV = [&](double r)
    {
        return 4.0*pi*r*r + 4.0*pi*l*r + 0.5*pi*l*l;
    };
    const double rhs = 2.0*beta*std::max(0.0, displacementPerStep)*V(cutoff);
    const double lo = std::min(sMin, sMax);
    // s^2 V'(c + s) increases with s: bisection on [0, sMax]
    if (sMax*sMax*dV(cutoff + sMax) <= rhs)
    {
        return sMax;
    }
    double a = 0.0;
    double b = sMax;
    for (int it = 0; it < 60; ++it)
    {
        const double m = 0.5*(a + b);
        (m*m*dV(cutoff + m) < rhs ? a : b) = m;
    }
    return std::max(0.5*(a + b), lo);
}


double fiberCore::VerletList::largestSkin
(
    double cutoff,
    double lMax,
    const PeriodicBox& box
)
{
    double s = HUGE_VAL;
    for (int d = 0; d < 3; ++d)
    {
        if (box.periodic[d])
        {
            s = std::min(s, 0.5*box.length[d]/1.01 - lMax - cutoff);
        }
    }
    return s;
}


bool fiberCore::VerletList::unwrap(const std::vector<Segment>& segments)
{
    const std::size_t N = segments.size();
    const double limit2 = 0.25*skin_*skin_;
    const bool periodic = unwrapImages_
     && (box_.periodic[0] || box_.periodic[1] || box_.periodic[2]);
    if (periodic)
    {
        wrap_.assign(N, std::array<int, 3>{{0, 0, 0}});
    }
    long nWrapped = 0;
    for (std::size_t k = 0; k < N; ++k)
    {
        Vector3 d0 = segments[k].x0 - ref0_[k];
        Vector3 d1 = segments[k].end() - ref1_[k];
        if (periodic)
        {
            // Whole box lengths are a wrap, not a motion (exact below L/2)
            bool wrapped = false;
            for (int a = 0; a < 3; ++a)
            {
                if (box_.periodic[a])
                {
                    const long n = std::lround(d0[a]/box_.length[a]);
                    if (n != 0)
                    {
                        const double D = static_cast<double>(n)*box_.length[a];
                        d0[a] -= D;
                        d1[a] -= D;
                        wrap_[k][a] = static_cast<int>(n);
                        wrapped = true;
                    }
                }
            }
            nWrapped += wrapped;
        }
        if (d0.squaredNorm() > limit2 || d1.squaredNorm() > limit2)
        {
            return false;
        }
    }
    if (nWrapped == 0)
    {
        return true;
    }

    // Move the wrapped references with their segments, and the pairs'
    // images: segment j + shift stays next to segment i
    for (std::size_t k = 0; k < N; ++k)
    {
        const std::array<int, 3>& n = wrap_[k];
        for (int a = 0; a < 3; ++a)
        {
            if (n[a] != 0)
            {
                const double D = static_cast<double>(n[a])*box_.length[a];
                ref0_[k][a] += D;
                ref1_[k][a] += D;
            }
        }
    }
    for (NeighbourPair& pr : pairs_)
    {
        const std::array<int, 3>& ni = wrap_[pr.i];
        const std::array<int, 3>& nj = wrap_[pr.j];
        for (int a = 0; a < 3; ++a)
        {
            if (ni[a] != nj[a])
            {
                const long m =
                    std::lround(pr.shift[a]/box_.length[a]) + ni[a] - nj[a];
                pr.shift[a] = box_.length[a]*static_cast<double>(m);
            }
        }
    }
    nWraps_ += nWrapped;
    return true;
}


bool fiberCore::VerletList::update
(
    const std::vector<Segment>& segments,
    const std::vector<SegmentId>& ids
)
{
    const std::size_t N = segments.size();
    bool rebuild = !valid_ || N != ref0_.size() || ids.size() != N;
    for (std::size_t k = 0; k < N && !rebuild; ++k)
    {
        rebuild =
            ids[k].fiber != refIds_[k].fiber
         || ids[k].index != refIds_[k].index;
    }
    if (!rebuild && (frozen_ || unwrap(segments)))
    {
        return false;
    }

    skin_ = nextSkin_;
    cells_.setRange(cutoff_ + skin_);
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
