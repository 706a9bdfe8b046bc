/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Test helpers: the O(N^2) reference neighbour search over all pairs and
    all 3^k periodic images (no minimum-image assumption), and random fiber
    configurations.

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_test_bruteForcePairs_H
#define fiberCore_test_bruteForcePairs_H

#include "geometry/ClosestPoints.H"
#include "neighbour/NeighbourPair.H"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <vector>

namespace fiberCore
{
namespace test
{

// A pair as (i, j, image index per axis), comparable
using PairKey = std::tuple<int, int, int, int, int>;

inline PairKey pairKey(const NeighbourPair& p, const PeriodicBox& box)
{
    std::array<int, 3> m{{0, 0, 0}};
    for (int d = 0; d < 3; ++d)
    {
        if (box.periodic[d])
        {
            m[d] = static_cast<int>(std::lround(p.shift[d]/box.length[d]));
        }
        else
        {
            EXPECT_EQ(p.shift[d], 0.0);
        }
    }
    return PairKey{p.i, p.j, m[0], m[1], m[2]};
}

inline std::set<PairKey> keys
(
    const std::vector<NeighbourPair>& pairs,
    const PeriodicBox& box
)
{
    std::set<PairKey> s;
    for (const NeighbourPair& p : pairs)
    {
        EXPECT_LT(p.i, p.j);
        const bool inserted = s.insert(pairKey(p, box)).second;
        EXPECT_TRUE(inserted) << "duplicate pair " << p.i << " " << p.j;
    }
    return s;
}

// All pairs i < j, not excluded, with some image closer than range
inline std::set<PairKey> bruteForcePairs
(
    const std::vector<Segment>& seg,
    const std::vector<SegmentId>& ids,
    double range,
    const PeriodicBox& box,
    int nExcluded
)
{
    std::set<PairKey> out;
    const int N = static_cast<int>(seg.size());
    std::array<int, 3> mMax;
    for (int d = 0; d < 3; ++d)
    {
        mMax[d] = box.periodic[d] ? 1 : 0;
    }
    for (int i = 0; i < N; ++i)
    for (int j = i + 1; j < N; ++j)
    {
        if (excludedPair(ids[i], ids[j], nExcluded))
        {
            continue;
        }
        int nImages = 0;
        for (int mx = -mMax[0]; mx <= mMax[0]; ++mx)
        for (int my = -mMax[1]; my <= mMax[1]; ++my)
        for (int mz = -mMax[2]; mz <= mMax[2]; ++mz)
        {
            const Vector3 shift
            (
                mx*box.length[0], my*box.length[1], mz*box.length[2]
            );
            Segment B = seg[j];
            B.x0 += shift;
            // Exact bound: closer than range needs centres within
            // (lA + lB)/2 + range
            if
            (
                (B.centre() - seg[i].centre()).norm()
              > 0.5*(seg[i].l + B.l) + range
            )
            {
                continue;
            }
            if (closestPoints(seg[i], B).G.norm() < range)
            {
                out.insert(PairKey{i, j, mx, my, mz});
                ++nImages;
            }
        }
        EXPECT_LE(nImages, 1) << "more than one image in range";
    }
    return out;
}

// nFibers random bent chains of m segments (length l, radius a, hinge
// angles up to maxAngle) with start points uniform in [0, L)^3
struct Configuration
{
    std::vector<Segment> segments;
    std::vector<SegmentId> ids;
};

inline Configuration randomFibers
(
    std::mt19937& gen,
    int nFibers,
    int m,
    double l,
    double a,
    const Vector3& L,
    double maxAngle = 0.6
)
{
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::normal_distribution<double> Nrm(0.0, 1.0);
    Configuration c;
    for (int f = 0; f < nFibers; ++f)
    {
        Vector3 x(U(gen)*L[0], U(gen)*L[1], U(gen)*L[2]);
        Vector3 p = Vector3(Nrm(gen), Nrm(gen), Nrm(gen)).normalized();
        for (int k = 0; k < m; ++k)
        {
            c.segments.push_back(Segment{x, p, l, a});
            c.ids.push_back(SegmentId{f, k});
            x += l*p;
            // Bend by a random angle about a random normal axis
            const Vector3 ax = p.cross(Vector3(Nrm(gen), Nrm(gen), Nrm(gen))).normalized();
            p = Eigen::AngleAxisd(maxAngle*U(gen), ax)*p;
            p.normalize();
        }
    }
    return c;
}

} // End namespace test
} // End namespace fiberCore

#endif
