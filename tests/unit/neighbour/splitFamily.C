/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Unit tests of fiberCore::familySeparated (when the pieces of a split
    may leave their family, docs/openfoam-layer.md "Breakage and the
    touching ends of a split"): the fresh cut of a split keeps the family;
    pieces moved beyond the cut-off end it; every pair that the exclusion
    hides counts (nExcluded 2), not only the cut pair; the distance is the
    one between the periodic images the neighbour search pairs (a piece
    rebuilt one box length away, as after a cut across a periodic face, is
    still touching).

\*---------------------------------------------------------------------------*/

#include "neighbour/SplitFamily.H"
#include "neighbour/CellList.H"
#include "geometry/ClosestPoints.H"

#include <cmath>

#include <gtest/gtest.h>

using namespace fiberCore;

namespace
{

constexpr double d = 0.1;
constexpr double a = 0.5*d;
const double cutoff = (2.0 + std::log(1e3)/10.0)*a;   // (2 + hc) a

//- A straight fiber of nSeg segments of length l along x from x0, split at
//  hinge h: fibers 0 (family indices 0..h-1) and 1 (h..nSeg-1)
FiberSet splitStraight(const Vector3& x0, int nSeg, double l, int h)
{
    FiberSet fs;
    fs.addStraightFiber(x0, Vector3(1, 0, 0), nSeg*l, nSeg,
        FiberMaterial{d, 1e3, 20});
    fs.splitFiber(0, h);
    return fs;
}

//- Move fiber f rigidly by s
void shift(FiberSet& fs, int f, const Vector3& s)
{
    for (int i = 0; i <= fs.nSegments(f); ++i)
    {
        fs.x[fs.hingeBegin(f) + i] += s;
    }
}

} // End anonymous namespace


TEST(splitFamily, freshCutKeepsTheFamily)
{
    FiberSet fs = splitStraight(Vector3(0, 0, 0), 5, 0.5, 2);
    const std::vector<int> members{0, 1}, first{0, 2};
    EXPECT_FALSE(familySeparated(fs, members, first, 1, cutoff, PeriodicBox()));
    EXPECT_EQ(familyHiddenDistance(fs, members, first, 1, PeriodicBox()), 0.0);
}


TEST(splitFamily, endsBeyondTheCutoffOnly)
{
    FiberSet fs = splitStraight(Vector3(0, 0, 0), 5, 0.5, 2);
    const std::vector<int> members{0, 1}, first{0, 2};
    // The second piece 0.99 and 1.01 cut-offs away, sideways
    shift(fs, 1, Vector3(0, 0.99*cutoff, 0));
    EXPECT_FALSE(familySeparated(fs, members, first, 1, cutoff, PeriodicBox()));
    shift(fs, 1, Vector3(0, 0.02*cutoff, 0));
    EXPECT_TRUE(familySeparated(fs, members, first, 1, cutoff, PeriodicBox()));
    // One member left (its sibling gone): separated
    EXPECT_TRUE(familySeparated(fs, {0}, {0}, 1, cutoff, PeriodicBox()));
}


TEST(splitFamily, membersInAnyOrder)
{
    // Two cuts (hinges 3 and 1): pieces [0], [1 2], [3 4] listed out of
    // family order, as fibers sorted by their new ids are
    FiberSet fs;
    fs.addStraightFiber(Vector3(0, 0, 0), Vector3(1, 0, 0), 2.5, 5,
        FiberMaterial{d, 1e3, 20});
    fs.splitFiber(0, 3);
    fs.splitFiber(0, 1);
    ASSERT_EQ(fs.nFibers(), 3);
    const std::vector<int> members{2, 0, 1}, first{3, 0, 1};
    EXPECT_FALSE(familySeparated(fs, members, first, 1, cutoff, PeriodicBox()));
    // Only the middle piece moved away: both of its cuts open
    shift(fs, 1, Vector3(0, 2*cutoff, 0));
    EXPECT_TRUE(familySeparated(fs, members, first, 1, cutoff, PeriodicBox()));
}


TEST(splitFamily, everyHiddenPairCounts)
{
    // Segments shorter than the cut-off (l = 1.2 a, nExcluded 2): the cut
    // pair (1, 2) apart beyond the cut-off while the pair (0, 2), also
    // hidden by the family, still overlaps
    const double l = 1.2*a;
    FiberSet fs;
    fs.addStraightFiber(Vector3(0, 0, 0), Vector3(1, 0, 0), 4*l, 4,
        FiberMaterial{d, 1e3, 20});
    fs.splitFiber(0, 2);
    // The second piece moved behind the start of the first: segment 2
    // across the x axis at x = -2 a (2 a from segment 0: h = 0, where the
    // force is Aev; 3.2 a from segment 1), segment 3 away from both
    const int h1 = fs.hingeBegin(1);
    fs.x[h1] = Vector3(-2*a, -0.6*a, 0);
    fs.p[fs.segBegin(1)] = Vector3(0, 1, 0);
    fs.p[fs.segBegin(1) + 1] = Vector3(-1, 0, 0);
    fs.rebuildHinges(1);
    const std::vector<int> members{0, 1}, first{0, 2};
    const Segment cutA = fs.segment(0, 1), cutB = fs.segment(1, 2);
    ASSERT_GT(closestPoints(cutA, cutB).G.norm(), cutoff);   // the cut pair: apart
    EXPECT_TRUE(familySeparated(fs, members, first, 1, cutoff, PeriodicBox()));
    EXPECT_FALSE(familySeparated(fs, members, first, 2, cutoff, PeriodicBox()));
    EXPECT_NEAR(familyHiddenDistance(fs, members, first, 2, PeriodicBox()),
        2*a, 1e-15);
}


TEST(splitFamily, periodicImages)
{
    // Cut across the periodic face x = 2 of a box of length 4: the second
    // piece is rebuilt in the other image, a box length away
    PeriodicBox box;
    box.length = Vector3(4, 4, 4);
    box.periodic = {{true, false, true}};
    FiberSet fs = splitStraight(Vector3(1.0, 0, 0), 4, 0.5, 2);
    shift(fs, 1, Vector3(-4, 0, 0));
    const std::vector<int> members{0, 1}, first{0, 2};
    // Unwrapped the pieces are far apart (the old test ended the family
    // here, and the search paired the touching ends at full overlap)
    EXPECT_TRUE(familySeparated(fs, members, first, 1, cutoff, PeriodicBox()));
    EXPECT_FALSE(familySeparated(fs, members, first, 1, cutoff, box));
    EXPECT_NEAR(familyHiddenDistance(fs, members, first, 1, box), 0.0, 1e-15);
    // The neighbour search pairs them in the same image: the cut pair is
    // found at zero distance once its ids differ
    std::vector<Segment> segs;
    fs.toSegments(segs);
    std::vector<SegmentId> ids{{0, 0}, {0, 1}, {1, 0}, {1, 1}};
    CellList cells(cutoff, box, 1);
    std::vector<NeighbourPair> pairs;
    cells.findPairs(segs, ids, pairs);
    bool found = false;
    for (const NeighbourPair& pr : pairs)
    {
        if (pr.i == 1 && pr.j == 2)
        {
            Segment B = segs[pr.j];
            B.x0 += pr.shift;
            EXPECT_NEAR(closestPoints(segs[pr.i], B).G.norm(), 0.0, 1e-15);
            found = true;
        }
    }
    EXPECT_TRUE(found);
    // Moved apart within the image: separated
    shift(fs, 1, Vector3(0, 0, 2*cutoff));
    EXPECT_TRUE(familySeparated(fs, members, first, 1, cutoff, box));
}
