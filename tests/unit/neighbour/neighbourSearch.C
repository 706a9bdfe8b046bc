/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Unit tests of the cell list and the Verlet list (MODEL.md "Neighbour
    search") against the O(N^2) all-images reference: the same set of pairs
    (with the same periodic image) for random configurations, periodic or
    not, with 2 cells per axis, and over random-motion sequences. Set
    equality is exact: both sides test the same closestPoints distance
    against the same range, so no tolerance enters.

\*---------------------------------------------------------------------------*/

#include "neighbour/CellList.H"
#include "neighbour/VerletList.H"
#include "neighbour/bruteForcePairs.H"

#include <gtest/gtest.h>

using namespace fiberCore;
using namespace fiberCore::test;

namespace
{

// Segments of length 1 and radius 0.1; contact cut-off (2 + 0.69) a
constexpr double l = 1.0;
constexpr double a = 0.1;
constexpr double cutoff = 0.269;
constexpr double skin = 0.1;

PeriodicBox makeBox(const Vector3& L, bool px, bool py, bool pz)
{
    PeriodicBox box;
    box.length = L;
    box.periodic = {{px, py, pz}};
    return box;
}

void expectSameAsBruteForce
(
    const Configuration& c,
    double range,
    const PeriodicBox& box,
    int nExcluded,
    int minPairs
)
{
    CellList cells(range, box, nExcluded);
    std::vector<NeighbourPair> pairs;
    cells.findPairs(c.segments, c.ids, pairs);
    const std::set<PairKey> found = keys(pairs, box);
    const std::set<PairKey> ref =
        bruteForcePairs(c.segments, c.ids, range, box, nExcluded);
    EXPECT_EQ(found.size(), pairs.size());
    EXPECT_EQ(found, ref);
    // Guard against a vacuous pass: the configuration has contacts
    EXPECT_GE(static_cast<int>(ref.size()), minPairs);
    // The image shift carried by each pair is what brings j next to i
    for (const NeighbourPair& p : pairs)
    {
        Segment B = c.segments[p.j];
        B.x0 += p.shift;
        EXPECT_LT(closestPoints(c.segments[p.i], B).G.norm(), range);
    }
}

} // End anonymous namespace


TEST(cellList, matchesBruteForceOpen)
{
    std::mt19937 gen(1);
    for (int trial = 0; trial < 3; ++trial)
    {
        const Configuration c = randomFibers(gen, 100, 5, l, a, Vector3(8, 8, 8));
        expectSameAsBruteForce(c, cutoff, PeriodicBox(), 1, 20);
    }
}

TEST(cellList, matchesBruteForcePeriodic)
{
    std::mt19937 gen(2);
    const Vector3 L(7, 6, 8);
    // All axes periodic, then each subset of one or two axes
    for (int mask = 1; mask < 8; ++mask)
    {
        const PeriodicBox box = makeBox(L, mask & 1, mask & 2, mask & 4);
        const Configuration c = randomFibers(gen, 80, 5, l, a, L);
        expectSameAsBruteForce(c, cutoff, box, 1, 20);
    }
}

TEST(cellList, twoCellsPerAxisNoDuplicates)
{
    // L = 2.2 (l + range) gives floor(L/bin) = 2 cells per periodic axis:
    // the wrapped stencil -1, 0, +1 hits the same neighbour cell twice and
    // must count it once (keys() fails on duplicates)
    std::mt19937 gen(3);
    const double range = cutoff + skin;
    const double L = 2.2*(l + range);
    const PeriodicBox box = makeBox(Vector3(L, L, L), true, true, true);
    for (int trial = 0; trial < 5; ++trial)
    {
        const Configuration c = randomFibers(gen, 12, 2, l, a, box.length);
        CellList cells(range, box, 1);
        std::vector<NeighbourPair> pairs;
        cells.findPairs(c.segments, c.ids, pairs);
        EXPECT_EQ(cells.nCells()[0], 2);
        expectSameAsBruteForce(c, range, box, 1, 3);
    }
    // A thin open slab: 1 cell across z, 2 periodic cells in x and y
    const PeriodicBox slab = makeBox(Vector3(L, L, 0), true, true, false);
    const Configuration c = randomFibers(gen, 12, 2, l, a, Vector3(L, L, 0.2));
    expectSameAsBruteForce(c, range, slab, 1, 3);
}

TEST(cellList, sameFiberExclusion)
{
    // A straight fiber of short segments (l = 1.5 a < (2 + hCut) a): the
    // hinge neighbours touch by construction and are always excluded; with
    // nExcluded = 1 the pairs (k, k+2) remain, with nExcluded = 2 they go
    std::vector<Segment> seg;
    std::vector<SegmentId> ids;
    for (int k = 0; k < 6; ++k)
    {
        seg.push_back(Segment{Vector3(1.5*a*k, 0, 0), Vector3(1, 0, 0), 1.5*a, a});
        ids.push_back(SegmentId{0, k});
    }
    CellList one(cutoff, PeriodicBox(), 1);
    CellList two(cutoff, PeriodicBox(), 2);
    std::vector<NeighbourPair> p1, p2;
    one.findPairs(seg, ids, p1);
    two.findPairs(seg, ids, p2);
    EXPECT_EQ(p1.size(), 4u);   // (0,2) (1,3) (2,4) (3,5): gap 1.5 a < 2.69 a
    for (const NeighbourPair& p : p1)
    {
        EXPECT_EQ(p.j - p.i, 2);
    }
    EXPECT_TRUE(p2.empty());
    // Relabel alternate segments as fiber 1: the touching (k, k+1) pairs
    // now belong to different fibers and are listed (5), besides the four
    // (k, k+2) pairs of index distance 2 in the same fiber
    for (auto& id : ids)
    {
        id.fiber = id.index % 2;
    }
    one.findPairs(seg, ids, p1);
    int nAdjacent = 0;
    for (const NeighbourPair& p : p1)
    {
        nAdjacent += (p.j - p.i == 1);
    }
    EXPECT_EQ(p1.size(), 9u);
    EXPECT_EQ(nAdjacent, 5);
}

TEST(cellList, rejectsTooSmallPeriodicBox)
{
    // Minimum image needs L > 2 (l_max + range)
    const PeriodicBox box = makeBox(Vector3(2.0, 10, 10), true, false, false);
    std::mt19937 gen(4);
    const Configuration c = randomFibers(gen, 5, 2, l, a, Vector3(2, 2, 2));
    CellList cells(cutoff, box, 1);
    std::vector<NeighbourPair> pairs;
    EXPECT_THROW(cells.findPairs(c.segments, c.ids, pairs), std::invalid_argument);
}

namespace
{

// Random motion: each fiber rigidly translated by up to stepSize per axis
// and rotated by up to stepAngle about its first hinge; positions wrapped
// into the box on periodic axes (a wrapped fiber jumps by L)
void moveRandomly
(
    std::mt19937& gen,
    Configuration& c,
    double stepSize,
    double stepAngle,
    const PeriodicBox& box
)
{
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::size_t k = 0;
    while (k < c.segments.size())
    {
        const int f = c.ids[k].fiber;
        const Vector3 dx = stepSize*Vector3(U(gen), U(gen), U(gen));
        const Eigen::AngleAxisd R
        (
            stepAngle*U(gen),
            Vector3(U(gen), U(gen), U(gen)).normalized()
        );
        const Vector3 pivot = c.segments[k].x0;
        Vector3 wrap = Vector3::Zero();
        for (int d = 0; d < 3; ++d)
        {
            if (box.periodic[d])
            {
                wrap[d] = -box.length[d]*std::floor((pivot[d] + dx[d])/box.length[d]);
            }
        }
        for (; k < c.segments.size() && c.ids[k].fiber == f; ++k)
        {
            Segment& s = c.segments[k];
            s.x0 = pivot + R*(s.x0 - pivot) + dx + wrap;
            s.p = (R*s.p).normalized();
        }
    }
}

void verletSequence(const PeriodicBox& box, const Vector3& L, unsigned seed)
{
    std::mt19937 gen(seed);
    Configuration c = randomFibers(gen, 60, 4, l, a, L);
    VerletList list(cutoff, skin, box, 1);
    std::vector<NeighbourPair> contacts;
    const int nSteps = 60;
    int nContacts = 0;
    for (int step = 0; step < nSteps; ++step)
    {
        list.update(c.segments, c.ids);
        list.contactPairs(c.segments, contacts);
        const std::set<PairKey> found = keys(contacts, box);
        const std::set<PairKey> ref = bruteForcePairs(c.segments, c.ids, cutoff, box, 1);
        EXPECT_EQ(found, ref) << "step " << step;
        nContacts += static_cast<int>(ref.size());
        // Random steps of up to skin/10 per axis and 0.003 rad about the
        // first hinge (the far end moves <= 4 l 0.003): end points random-
        // walk past skin/2 after several steps, so the list is reused
        moveRandomly(gen, c, skin/10.0, 0.003, box);
    }
    EXPECT_GT(nContacts, 5*nSteps);
    EXPECT_GT(list.nBuilds(), 3);
    EXPECT_LT(list.nBuilds(), nSteps/2);
}

} // End anonymous namespace


TEST(verletList, sameContactsAsBruteForceOpen)
{
    verletSequence(PeriodicBox(), Vector3(6, 6, 6), 5);
}

TEST(verletList, sameContactsAsBruteForcePeriodic)
{
    const Vector3 L(6, 6, 6);
    verletSequence(makeBox(L, true, true, true), L, 6);
    verletSequence(makeBox(L, true, false, true), L, 7);
}

TEST(verletList, rebuildsOnIdChange)
{
    // Breakage relabels segments: the list must rebuild even without motion
    std::mt19937 gen(8);
    Configuration c = randomFibers(gen, 20, 4, l, a, Vector3(4, 4, 4));
    VerletList list(cutoff, skin, PeriodicBox(), 1);
    EXPECT_TRUE(list.update(c.segments, c.ids));
    EXPECT_FALSE(list.update(c.segments, c.ids));
    c.ids[5].fiber = 1000;
    c.ids[5].index = 0;
    EXPECT_TRUE(list.update(c.segments, c.ids));
    list.requestRebuild();
    EXPECT_TRUE(list.update(c.segments, c.ids));
    EXPECT_EQ(list.nBuilds(), 3);
}
