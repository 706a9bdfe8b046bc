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

#include <algorithm>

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
    const PeriodicBox& box,
    bool wrapInto = true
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
            if (box.periodic[d] && wrapInto)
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
    int nPruned = 0;
    for (int step = 0; step < nSteps; ++step)
    {
        list.update(c.segments, c.ids);
        list.contactPairs(c.segments, contacts);
        const std::set<PairKey> found = keys(contacts, box);
        const std::set<PairKey> ref = bruteForcePairs(c.segments, c.ids, cutoff, box, 1);
        EXPECT_EQ(found, ref) << "step " << step;
        nContacts += static_cast<int>(ref.size());
        // The candidates handed to the contact loads: a subset of the
        // listed pairs (the brute-force check above ran on them), fewer
        // while the list is young (pairs farther than the cut-off plus
        // twice the displacement since the build are left out)
        const std::set<PairKey> cand = keys(list.pairs(), box);
        const std::set<PairKey> listed = keys(list.listedPairs(), box);
        EXPECT_TRUE
        (
            std::includes(listed.begin(), listed.end(), cand.begin(), cand.end())
        ) << "step " << step;
        nPruned += list.pairs().size() < list.listedPairs().size();
        // Random steps of up to skin/10 per axis and 0.003 rad about the
        // first hinge (the far end moves <= 4 l 0.003): end points random-
        // walk past skin/2 after several steps, so the list is reused
        moveRandomly(gen, c, skin/10.0, 0.003, box);
    }
    EXPECT_GT(nContacts, 5*nSteps);
    EXPECT_GT(list.nBuilds(), 3);
    EXPECT_LT(list.nBuilds(), nSteps/2);
    EXPECT_GT(nPruned, nSteps/2);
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


namespace
{

// The same random motion with and without wrapping into the box: the
// contacts equal brute force in both frames at every step, and wrapping
// adds no build (the wraps are taken out of the displacement)
struct WrapRun
{
    int nBuilds;
    long nWraps;
    int nContacts;
};

WrapRun wrapSequence
(
    const PeriodicBox& box,
    bool wrapInto,
    unsigned seed,
    bool unwrapImages = true
)
{
    std::mt19937 gen(seed);
    Configuration c = randomFibers(gen, 60, 4, l, a, box.length);
    VerletList list(cutoff, skin, box, 1);
    list.unwrapImages(unwrapImages);
    std::vector<NeighbourPair> contacts;
    int nContacts = 0;
    for (int step = 0; step < 80; ++step)
    {
        list.update(c.segments, c.ids);
        list.contactPairs(c.segments, contacts);
        const std::set<PairKey> found = keys(contacts, box);
        const std::set<PairKey> ref = bruteForcePairs(c.segments, c.ids, cutoff, box, 1);
        EXPECT_EQ(found, ref) << "step " << step << (wrapInto ? " (wrapped)" : "");
        nContacts += static_cast<int>(ref.size());
        // A drift of skin/10 per step along (1, 0, 1) on top of the random
        // steps: fibers cross the periodic faces of both axes often
        moveRandomly(gen, c, skin/10.0, 0.003, box, false);
        for (Segment& s : c.segments)
        {
            s.x0 += Vector3(0.1*skin, 0.0, 0.1*skin);
        }
        if (wrapInto)
        {
            std::size_t k = 0;
            while (k < c.segments.size())
            {
                const int f = c.ids[k].fiber;
                const Vector3 pivot = c.segments[k].x0;
                Vector3 w = Vector3::Zero();
                for (int d = 0; d < 3; ++d)
                {
                    if (box.periodic[d])
                    {
                        w[d] = -box.length[d]*std::floor(pivot[d]/box.length[d]);
                    }
                }
                for (; k < c.segments.size() && c.ids[k].fiber == f; ++k)
                {
                    c.segments[k].x0 += w;
                }
            }
        }
    }
    return WrapRun{list.nBuilds(), list.nWraps(), nContacts};
}

} // End anonymous namespace


TEST(verletList, periodicWrapsNeedNoRebuild)
{
    const PeriodicBox box = makeBox(Vector3(6, 6, 6), true, false, true);
    const WrapRun wrapped = wrapSequence(box, true, 21);
    const WrapRun unwrapped = wrapSequence(box, false, 21);
    // Fibers did cross (segments' wraps counted), the list was reused
    EXPECT_GT(wrapped.nWraps, 40);
    EXPECT_EQ(unwrapped.nWraps, 0);
    EXPECT_GT(wrapped.nContacts, 5*80);
    EXPECT_EQ(wrapped.nContacts, unwrapped.nContacts);
    // The displacement modulo the box is the same in both frames up to
    // rounding of the wrapped coordinates: the same builds
    EXPECT_EQ(wrapped.nBuilds, unwrapped.nBuilds);
    EXPECT_LT(wrapped.nBuilds, 40);
    // The old behaviour (a wrap counted as a motion) rebuilds more, and
    // is still exact: the test can tell the two apart
    const WrapRun old = wrapSequence(box, true, 21, false);
    EXPECT_EQ(old.nWraps, 0);
    EXPECT_GT(old.nBuilds, wrapped.nBuilds);
    EXPECT_EQ(old.nContacts, wrapped.nContacts);
}

TEST(verletList, frozenListMissesContacts)
{
    // Negative control of the brute-force comparison: a list that is never
    // rebuilt (test hook) misses contacts once the fibers have moved
    const PeriodicBox box = makeBox(Vector3(6, 6, 6), true, true, true);
    std::mt19937 gen(22);
    Configuration c = randomFibers(gen, 60, 4, l, a, box.length);
    VerletList list(cutoff, skin, box, 1);
    list.update(c.segments, c.ids);
    list.freeze(true);
    std::vector<NeighbourPair> contacts;
    int nMissed = 0;
    for (int step = 0; step < 60; ++step)
    {
        moveRandomly(gen, c, skin/10.0, 0.003, box);
        EXPECT_FALSE(list.update(c.segments, c.ids));
        list.contactPairs(c.segments, contacts);
        const std::set<PairKey> found = keys(contacts, box);
        const std::set<PairKey> ref = bruteForcePairs(c.segments, c.ids, cutoff, box, 1);
        for (const PairKey& k : ref)
        {
            nMissed += !found.count(k);
        }
    }
    EXPECT_GT(nMissed, 10);
    EXPECT_EQ(list.nBuilds(), 1);
}

TEST(verletList, pairOrderIndependentOfSkin)
{
    // Sorted by (i, j): the contact pairs, and so the force summation
    // order, are the same sequence for any skin
    const PeriodicBox box = makeBox(Vector3(6, 6, 6), true, false, true);
    std::mt19937 gen(23);
    const Configuration c = randomFibers(gen, 60, 4, l, a, box.length);
    std::vector<std::vector<NeighbourPair>> lists;
    for (const double s : {0.01, 0.1, 0.5})
    {
        VerletList list(cutoff, s, box, 1);
        list.update(c.segments, c.ids);
        for (std::size_t q = 1; q < list.pairs().size(); ++q)
        {
            const NeighbourPair& p = list.pairs()[q - 1];
            const NeighbourPair& r = list.pairs()[q];
            EXPECT_TRUE(p.i < r.i || (p.i == r.i && p.j < r.j));
        }
        lists.emplace_back();
        list.contactPairs(c.segments, lists.back());
    }
    ASSERT_GT(lists[0].size(), 10u);
    for (std::size_t m = 1; m < lists.size(); ++m)
    {
        ASSERT_EQ(lists[m].size(), lists[0].size());
        for (std::size_t q = 0; q < lists[0].size(); ++q)
        {
            EXPECT_EQ(lists[m][q].i, lists[0][q].i);
            EXPECT_EQ(lists[m][q].j, lists[0][q].j);
            EXPECT_EQ(lists[m][q].shift, lists[0][q].shift);
        }
    }
}

TEST(verletList, skinRule)
{
    // Long segments (l >> c): s = sqrt(2 beta c Delta), within [sMin, sMax]
    const double sLong = VerletList::optimalSkin(0.2, 1e6, 0.01, 20.0, 0.0, 10.0);
    EXPECT_NEAR(sLong, std::sqrt(0.08), 1e-5*std::sqrt(0.08));
    EXPECT_DOUBLE_EQ(VerletList::optimalSkin(0.2, 1.0, 0.0, 20.0, 0.02, 10.0), 0.02);
    EXPECT_DOUBLE_EQ(VerletList::optimalSkin(0.2, 1.0, 1.0, 20.0, 0.02, 0.5), 0.5);
    // (a box too small for sMin: sMax wins)
    EXPECT_DOUBLE_EQ(VerletList::optimalSkin(0.2, 1.0, 0.0, 20.0, 0.02, 0.01), 0.01);
    // Points (l = 0): V ~ r^3, s^2 3 (c + s)^2 = 2 beta Delta c^3
    const double s0 = VerletList::optimalSkin(0.2, 0.0, 0.01, 20.0, 0.0, 10.0);
    EXPECT_NEAR(3.0*s0*s0*(0.2 + s0)*(0.2 + s0), 2.0*20.0*0.01*0.008, 1e-12);
    // It is the minimum of the cost model V(c + s)/V(c) + beta 2 Delta/s
    const double pi = 3.14159265358979323846;
    const double lSeg = 0.4;
    auto V = [&](double r)
    {
        return (4.0*pi/3.0)*r*r*r + 2.0*pi*lSeg*r*r + 0.5*pi*lSeg*lSeg*r;
    };
    auto cost = [&](double sk) { return V(0.2 + sk)/V(0.2) + 20.0*2.0*0.01/sk; };
    const double sOpt = VerletList::optimalSkin(0.2, lSeg, 0.01, 20.0, 0.0, 10.0);
    EXPECT_LT(cost(sOpt), cost(0.9*sOpt));
    EXPECT_LT(cost(sOpt), cost(1.1*sOpt));
    // The periodic box allows L/2/1.01 - lMax - c
    const PeriodicBox box = makeBox(Vector3(6, 8, 6), false, true, false);
    EXPECT_DOUBLE_EQ(VerletList::largestSkin(0.2, 1.0, box), 4.0/1.01 - 1.2);
    EXPECT_EQ(VerletList::largestSkin(0.2, 1.0, PeriodicBox()), HUGE_VAL);
    // A new skin applies from the next build
    std::mt19937 gen(24);
    const Configuration c = randomFibers(gen, 20, 4, l, a, Vector3(4, 4, 4));
    VerletList list(cutoff, 0.1, PeriodicBox(), 1);
    list.update(c.segments, c.ids);
    list.setSkin(0.3);
    EXPECT_DOUBLE_EQ(list.skin(), 0.1);
    list.requestRebuild();
    list.update(c.segments, c.ids);
    EXPECT_DOUBLE_EQ(list.skin(), 0.3);
    EXPECT_THROW(list.setSkin(0.0), std::invalid_argument);
}


namespace
{

// Simple shear u_x = gdot (y - 3) in a box periodic in x and z (walls in
// y), every segment carried by the flow (its first end affinely, its axis
// rotated with F and renormalised) plus a small random walk; fibers wrap
// into the box in x. Both lists must equal brute force at every step.
struct ShearRun
{
    int nBuilds;
    long nWraps;
    long nAffineReuses;
    int nContacts;
    int nMissed;
};

ShearRun shearSequence
(
    bool affine,
    double jitter,
    bool frozen,
    unsigned seed,
    bool aligned = false,
    int nSteps = 150
)
{
    const PeriodicBox box = makeBox(Vector3(6, 6, 6), true, false, true);
    std::mt19937 gen(seed);
    Configuration c = randomFibers(gen, 60, 4, l, a, box.length);
    if (aligned)
    {
        // Axes along x or z, which simple shear maps onto themselves:
        // the motion is then exactly affine
        for (std::size_t k = 0; k < c.segments.size(); ++k)
        {
            c.segments[k].p = k % 2 ? Vector3(1, 0, 0) : Vector3(0, 0, 1);
        }
    }
    const double gdt = 0.004;
    VerletList::LinearFlow flow;
    flow.G(0, 1) = gdt;         // per unit time, dt = 1
    flow.u0 = -flow.G*Vector3(0, 3, 0);
    const Matrix3& G = flow.G;
    VerletList list(cutoff, skin, box, 1);
    if (affine)
    {
        list.setLinearFlow(flow);
    }
    std::vector<NeighbourPair> contacts;
    ShearRun r{0, 0, 0, 0, 0};
    for (int step = 0; step < nSteps; ++step)
    {
        list.update(c.segments, c.ids);
        list.freeze(frozen);
        list.contactPairs(c.segments, contacts);
        const std::set<PairKey> found = keys(contacts, box);
        const std::set<PairKey> ref = bruteForcePairs(c.segments, c.ids, cutoff, box, 1);
        for (const PairKey& k : ref)
        {
            r.nMissed += !found.count(k);
        }
        if (!frozen)
        {
            EXPECT_EQ(found, ref) << "step " << step;
        }
        r.nContacts += static_cast<int>(ref.size());
        if (jitter > 0.0)
        {
            moveRandomly(gen, c, jitter, 0.001, box, false);
        }
        const Matrix3 F = Matrix3::Identity() + G;
        for (Segment& s : c.segments)
        {
            s.x0 += G*(s.x0 - Vector3(0, 3, 0));
            s.p = (F*s.p).normalized();
        }
        std::size_t k = 0;
        while (k < c.segments.size())
        {
            const int f = c.ids[k].fiber;
            const double w =
                -box.length[0]*std::floor(c.segments[k].x0[0]/box.length[0]);
            for (; k < c.segments.size() && c.ids[k].fiber == f; ++k)
            {
                c.segments[k].x0[0] += w;
            }
        }
        list.advance(1.0);
    }
    r.nBuilds = list.nBuilds();
    r.nWraps = list.nWraps();
    r.nAffineReuses = list.nAffineReuses();
    return r;
}

} // End anonymous namespace


TEST(verletList, affineShearNeedsFewerBuilds)
{
    // Walls at y = 0, 6 move by gdot dt 3 = 0.012 = 0.12 skin per step:
    // the plain test rebuilds every ~4 steps, the affine one only for the
    // non-affine walk and the shrinking sigma_min(F) (strain ~ skin/c)
    const ShearRun plain = shearSequence(false, skin/40.0, false, 31);
    const ShearRun affine = shearSequence(true, skin/40.0, false, 31);
    EXPECT_EQ(plain.nContacts, affine.nContacts);
    EXPECT_GT(affine.nContacts, 5*150);
    EXPECT_GT(affine.nWraps, 20);
    EXPECT_EQ(plain.nAffineReuses, 0);
    EXPECT_GT(affine.nAffineReuses, 50);
    EXPECT_GT(plain.nBuilds, 25);
    EXPECT_LT(2*affine.nBuilds, plain.nBuilds);
}

TEST(verletList, affineListRebuildsForTheAffineApproach)
{
    // Purely affine motion (axes along x or z, no random walk): the
    // non-affine displacement is rounding only, so only the sigma_min(F)
    // bound can trigger a build. It allows a strain of about 1 - (c/(c +
    // s))^2 = 0.47 per list; strain 1 over 250 steps needs 3 builds. A list
    // that ignored the affine approach would never rebuild and miss
    // contacts, which brute force would catch at every step
    const ShearRun pure = shearSequence(true, 0.0, false, 32, true, 250);
    EXPECT_EQ(pure.nBuilds, 3);
    EXPECT_GT(pure.nAffineReuses, 200);
    EXPECT_GT(pure.nContacts, 5*250);
    EXPECT_EQ(pure.nMissed, 0);
    // Negative control: the same motion with the list frozen after its
    // first build misses contacts
    const ShearRun frozen = shearSequence(true, 0.0, true, 32, true, 250);
    EXPECT_EQ(frozen.nBuilds, 1);
    EXPECT_GT(frozen.nMissed, 10);
}

TEST(verletList, affineBoundsAndFit)
{
    // sigma_min(I + gamma e_x e_y) = sqrt(1 + g^2/2 - g sqrt(1 + g^2/4));
    // the Gershgorin bound sqrt(1 - gamma) lies below it, within O(g^2)
    for (const double g : {1e-3, 0.05, 0.3})
    {
        Matrix3 E = Matrix3::Zero();
        E(0, 1) = g;
        const double exact = std::sqrt(1 + 0.5*g*g - g*std::sqrt(1 + 0.25*g*g));
        const double bound = VerletList::sigmaMinBound(E);
        EXPECT_LE(bound, exact);
        EXPECT_GT(bound, exact - g*g);
    }
    EXPECT_EQ(VerletList::sigmaMinBound(Matrix3::Identity()*-1.0), 0.0);
    // A velocity varying along a periodic axis would shear the images
    const PeriodicBox box = makeBox(Vector3(6, 6, 6), true, false, true);
    VerletList list(cutoff, skin, box, 1);
    Matrix3 bad = Matrix3::Zero();
    bad(1, 0) = 1.0;
    VerletList::LinearFlow badFlow;
    badFlow.G = bad;
    EXPECT_THROW(list.setLinearFlow(badFlow), std::invalid_argument);
    // The fit recovers a linear field over the non-periodic axis only
    std::mt19937 gen(33);
    const Configuration c = randomFibers(gen, 30, 4, l, a, box.length);
    std::vector<Vector3> v;
    for (const Segment& s : c.segments)
    {
        v.push_back(Vector3(0.5 + 2.0*s.x0[1], -1.0, 0.25*s.x0[1]));
    }
    const VerletList::LinearFlow fit = VerletList::fitLinearFlow(c.segments, v, box);
    EXPECT_NEAR(fit.G(0, 1), 2.0, 1e-12);
    EXPECT_NEAR(fit.G(2, 1), 0.25, 1e-12);
    EXPECT_NEAR(fit.u0[0], 0.5, 1e-11);
    EXPECT_NEAR(fit.u0[1], -1.0, 1e-12);
    EXPECT_EQ(fit.G.col(0).norm() + fit.G.col(2).norm(), 0.0);
}
