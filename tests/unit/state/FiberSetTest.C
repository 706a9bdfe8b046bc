/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    FiberSet (MODEL.md "Fibers"): contiguous per-fiber layout, segment
    view for the contact code, hinge rebuild, periodic unwrapping, ids.

\*---------------------------------------------------------------------------*/

#include "state/FiberSet.H"
#include <gtest/gtest.h>

using namespace fiberCore;

TEST(FiberSet, LayoutAndSegments)
{
    FiberSet fs;
    const FiberMaterial m{2e-5, 1e9, 1e8};
    fs.addStraightFiber(Vector3(0, 0, 0), Vector3(2, 0, 0), 3e-4, 3, m);
    fs.addFiber(Vector3(1, 1, 1), {Vector3(0, 1, 0), Vector3(0, 0, 3)},
        {1e-4, 2e-4}, m, 42);
    fs.addStraightFiber(Vector3(0, 0, 1), Vector3(0, 0, 1), 1e-4, 1, m);
    EXPECT_EQ(fs.nFibers(), 3);
    EXPECT_EQ(fs.nSegments(), 6);
    EXPECT_EQ(fs.segBegin(1), 3);
    EXPECT_EQ(fs.hingeBegin(1), 4);
    EXPECT_EQ(fs.hingeBegin(2), 7);
    EXPECT_EQ(fs.x.size(), size_t(9));
    EXPECT_EQ(fs.maxSegments(), 3);
    EXPECT_EQ(fs.id[0], 0);
    EXPECT_EQ(fs.id[1], 42);
    EXPECT_EQ(fs.id[2], 43);                      // ids stay unique
    EXPECT_DOUBLE_EQ(fs.p[0].norm(), 1.0);        // directions normalised
    EXPECT_EQ(fs.fiberOf(0), 0);
    EXPECT_EQ(fs.fiberOf(3), 1);
    EXPECT_EQ(fs.fiberOf(5), 2);

    std::vector<Segment> segs;
    fs.toSegments(segs);
    ASSERT_EQ(segs.size(), size_t(6));
    EXPECT_LT((segs[4].x0 - Vector3(1, 1 + 1e-4, 1)).norm(), 1e-15);
    EXPECT_LT((segs[4].end() - Vector3(1, 1 + 1e-4, 1 + 2e-4)).norm(), 1e-15);
    EXPECT_DOUBLE_EQ(segs[4].a, 1e-5);
    EXPECT_NEAR(fs.contourLength(1), 3e-4, 1e-18);
    EXPECT_NEAR(fs.hingeAngle(1, 1), M_PI/2, 1e-15);
    EXPECT_NEAR(m.areaMoment(), M_PI*std::pow(2e-5, 4)/64, 1e-35);
}


TEST(FiberSet, RebuildHingesFromFirst)
{
    FiberSet fs;
    fs.addStraightFiber(Vector3(0, 0, 0), Vector3(1, 0, 0), 4, 4,
        FiberMaterial{0.1, 1, 1});
    fs.p[1] = Vector3(0, 1, 0);
    fs.x[0] = Vector3(1, 2, 3);
    fs.rebuildHinges(0);
    EXPECT_EQ(fs.x[1], Vector3(2, 2, 3));
    EXPECT_EQ(fs.x[2], Vector3(2, 3, 3));
    EXPECT_EQ(fs.x[4], Vector3(4, 3, 3));
}


TEST(FiberSet, UnwrapPeriodic)
{
    // A chain crossing the x and z faces of a 1 x inf x 1 box (y not
    // periodic), hinges wrapped into the box: unwrapping restores it
    const Vector3 box(1.0, 0.0, 1.0);
    FiberSet ref;
    ref.addFiber(Vector3(0.8, 0.5, 0.9),
        {Vector3(1, 0.2, 0.5), Vector3(1, -0.1, 0.3), Vector3(0.5, 0.5, 1)},
        {0.3, 0.3, 0.3}, FiberMaterial{0.01, 1, 1});
    FiberSet fs = ref;
    for (Vector3& xi : fs.x)
    {
        for (int c : {0, 2})
        {
            xi[c] -= std::floor(xi[c]/box[c])*box[c];
        }
    }
    ASSERT_GT((fs.x[3] - ref.x[3]).norm(), 0.5);   // really wrapped
    fs.unwrapPeriodic(0, box);
    for (size_t i = 0; i < fs.x.size(); ++i)
    {
        EXPECT_LT((fs.x[i] - ref.x[i]).norm(), 1e-14);
    }
}


TEST(FiberSet, SplitRejectsEndHinges)
{
    FiberSet fs;
    fs.addStraightFiber(Vector3::Zero(), Vector3(1, 0, 0), 3, 3,
        FiberMaterial{0.1, 1, 1});
    EXPECT_THROW(fs.splitFiber(0, 0), std::out_of_range);
    EXPECT_THROW(fs.splitFiber(0, 3), std::out_of_range);
    EXPECT_EQ(fs.splitFiber(0, 1), 1);
    EXPECT_EQ(fs.nSegments(0), 1);
    EXPECT_EQ(fs.nSegments(1), 2);
}
