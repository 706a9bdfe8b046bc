/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Breakage (MODEL.md "Breakage"): theta_crit = 2 sigmaU l_h/(E d); a fiber
    whose hinge angle grows by less than 1e-3 theta_crit per step, checked
    every step, breaks at theta_crit (1 +- 1e-3) and not below; the split
    leaves geometry unchanged, keeps segment bookkeeping and gives new
    unique ids.

\*---------------------------------------------------------------------------*/

#include "breakage/HingeBreakage.H"
#include "integrate/FiberStepper.H"
#include "integrate/Rotation.H"
#include "hydrodynamics/BeadChain.H"
#include "flow/AnalyticFlows.H"
#include <gtest/gtest.h>
#include <set>

using namespace fiberCore;

TEST(Breakage, CriticalAngle)
{
    // l_h = k d: 2 k sigmaU/E independent of d
    EXPECT_DOUBLE_EQ(criticalAngle(2e9, 5*15e-6, 72e9, 15e-6), 2*5*2e9/72e9);
    EXPECT_DOUBLE_EQ(criticalAngle(2e9, 5*1e-3, 72e9, 1e-3), 2*5*2e9/72e9);
}


TEST(Breakage, KinematicRampBreaksAtCriticalAngle)
{
    // Angle ramped by 1e-4 theta_crit per step, checked every step: the
    // first angle above theta_crit is within one increment of it
    const double d = 15e-6, E = 72e9, sigmaU = 2e8;
    FiberSet fs;
    fs.addStraightFiber(Vector3::Zero(), Vector3(1, 0, 0), 10*d, 2,
        FiberMaterial{d, E, sigmaU});
    const double thc = criticalAngle(sigmaU, 5*d, E, d);
    HingeBreakage brk(1);
    const double dth = 1e-4*thc;
    long step = 0;
    double lastBelow = 0;
    while (fs.nFibers() == 1 && step < 20000)
    {
        fs.p[1] = rotate(fs.p[1], Vector3(0, 0, dth));
        fs.rebuildHinges(0);
        const double th = fs.hingeAngle(0, 1);
        if (brk.check(fs, ++step) == 0)
        {
            EXPECT_LE(th, thc);
            lastBelow = th;
        }
        else
        {
            EXPECT_GT(th, thc);
            EXPECT_NEAR(th/thc, 1.0, 1e-3);
        }
    }
    ASSERT_EQ(fs.nFibers(), 2);
    EXPECT_NEAR(lastBelow/thc, 1.0, 1e-3);
}


TEST(Breakage, DynamicBendingUnderEndLoadsBreaksAtCriticalAngle)
{
    // Quiescent fluid, two-segment fiber, equal transverse end forces and
    // an opposite force at the hinge (zero net force): the hinge closes
    // towards theta_eq = F l lh/(EI) > theta_crit; dt chosen so that the
    // angle grows by < 1e-3 theta_crit per step (measured in the test).
    const double d = 1.0, E = 1e4, eta = 1.0;
    const double l = 5.0, sigmaU = 1e2;
    const double thc = criticalAngle(sigmaU, l, E, d);    // 0.1
    FiberSet fs;
    fs.addStraightFiber(Vector3::Zero(), Vector3(1, 0, 0), 2*l, 2,
        FiberMaterial{d, E, sigmaU});
    const double EI = E*M_PI/64;
    const double F = 2*thc*EI/(l*l);                      // theta_eq ~ 2 thc
    BeadChain hydro;
    UniformFlow still(Vector3::Zero(), eta);
    StepperSettings set;
    set.scheme = TimeScheme::euler;
    set.bending.implicit = true;
    FiberStepper st(hydro, set, 2);
    HingeBreakage brk(1);
    SegmentLoads loads;
    // Relaxation rate (tests/unit/bending): lambda = k/(pi eta a^3 n (n^2+3))
    // = 1.78 here; initial dtheta/dt ~ lambda theta_eq = 0.36, so
    // dt = 2e-4 gives increments ~7e-5 < 1e-4 = 1e-3 theta_crit
    const double dt = 2e-4;
    double thOld = 0, maxInc = 0;
    bool broke = false;
    for (long n = 1; n < 20000 && !broke; ++n)
    {
        loads.reset(fs.nSegments());
        const Vector3 n0 = Vector3(-fs.p[0].y(), fs.p[0].x(), 0);
        const Vector3 n1 = Vector3(-fs.p[1].y(), fs.p[1].x(), 0);
        loads.add(0, Vector3::Zero(), F*n0);              // free end of 0
        loads.add(0, l*fs.p[0], -F*n0);                   // at the hinge
        loads.add(1, l*fs.p[1], F*n1);                    // free end of 1
        loads.add(1, Vector3::Zero(), -F*n1);
        ASSERT_TRUE(st.step(fs, still, n*dt, dt, &loads).ok());
        const double th = fs.hingeAngle(0, 1);
        maxInc = std::max(maxInc, th - thOld);
        thOld = th;
        if (brk.check(fs, n) > 0)
        {
            broke = true;
            EXPECT_NEAR(th/thc, 1.0, 1e-3);
        }
        else
        {
            EXPECT_LE(th, thc);
        }
    }
    EXPECT_TRUE(broke);
    EXPECT_LT(maxInc, 1e-3*thc);
    std::printf("dynamic: max increment %.2e theta_crit\n", maxInc/thc);
}


TEST(Breakage, SplitKeepsGeometryAndBookkeeping)
{
    const double d = 1.0, E = 1e4, sigmaU = 1e2;
    FiberSet fs;
    fs.addStraightFiber(Vector3(-5, 0, 0), Vector3(0, 1, 0), 12, 3,
        FiberMaterial{d, E, sigmaU});
    // Fiber 1: 5 segments, hinge 2 above, hinge 4 below critical
    std::vector<Vector3> dirs{{1, 0, 0}, {1, 0, 0}, {1, 0.5, 0}, {1, 0.5, 0},
        {1, 0.51, 0}};
    fs.addFiber(Vector3(0, 0, 1), dirs, {2, 2, 3, 3, 2.5},
        FiberMaterial{d, E, sigmaU});
    fs.addStraightFiber(Vector3(0, 5, 0), Vector3(0, 0, 1), 6, 2,
        FiberMaterial{d, E, sigmaU});
    std::vector<Segment> before;
    fs.toSegments(before);
    const std::vector<Vector3> pBefore = fs.p;
    const std::vector<double> lBefore = fs.l;
    double Ltot = 0;
    for (double li : fs.l) Ltot += li;
    const std::vector<long> idsBefore = fs.id;

    HingeBreakage brk(3);
    EXPECT_EQ(brk.check(fs, 2), 0);               // not a check step
    EXPECT_EQ(brk.check(fs, 3), 1);

    ASSERT_EQ(fs.nFibers(), 4);
    EXPECT_EQ(fs.nSegments(), 10);
    EXPECT_EQ(fs.nSegments(1), 2);
    EXPECT_EQ(fs.nSegments(2), 3);
    EXPECT_EQ(fs.segBegin(2), 5);
    EXPECT_EQ(fs.segBegin(3), 8);
    EXPECT_EQ(fs.fiberOf(4), 1);
    EXPECT_EQ(fs.fiberOf(5), 2);
    // Geometry: the same segments in the same global order, bitwise
    std::vector<Segment> after;
    fs.toSegments(after);
    ASSERT_EQ(after.size(), before.size());
    for (size_t k = 0; k < after.size(); ++k)
    {
        EXPECT_EQ(after[k].x0, before[k].x0);
        EXPECT_EQ(after[k].p, before[k].p);
        EXPECT_EQ(after[k].l, before[k].l);
    }
    EXPECT_EQ(fs.p, pBefore);
    EXPECT_EQ(fs.l, lBefore);
    double Lafter = 0;
    for (int f = 0; f < fs.nFibers(); ++f) Lafter += fs.contourLength(f);
    EXPECT_EQ(Lafter, Ltot);                      // exact
    EXPECT_EQ(fs.x.size(), size_t(10 + 4));
    // The break hinge is the end of piece 1 and the start of piece 2
    EXPECT_EQ(fs.x[fs.hingeBegin(1) + 2], fs.x[fs.hingeBegin(2)]);
    // Ids: untouched fibers keep theirs, the pieces get new unique ones
    EXPECT_EQ(fs.id[0], idsBefore[0]);
    EXPECT_EQ(fs.id[3], idsBefore[2]);
    std::set<long> ids(fs.id.begin(), fs.id.end());
    EXPECT_EQ(ids.size(), size_t(4));
    for (int f : {1, 2})
    {
        for (long old : idsBefore)
        {
            EXPECT_NE(fs.id[f], old);
        }
        EXPECT_EQ(fs.hasHistory[f], 0);
    }
    // Rebuilding the pieces reproduces them (no hidden offset error)
    const std::vector<Vector3> x = fs.x;
    for (int f = 0; f < fs.nFibers(); ++f) fs.rebuildHinges(f);
    for (size_t i = 0; i < x.size(); ++i)
    {
        EXPECT_LT((fs.x[i] - x[i]).norm(), 1e-14);
    }
}


TEST(Breakage, CutRecords)
{
    // Fiber 0 (id 0): straight, no cut. Fiber 1 (id 1): hinges 1 and 3
    // above theta_crit = 2 sigmaU l_h/(E d) = 0.2 (l_h = 1), hinge 2 and 4
    // below. Fiber 2 (id 2): hinge 1 above.
    const double d = 1.0, E = 1e3, sigmaU = 1e2;
    const FiberMaterial m{d, E, sigmaU};
    FiberSet fs;
    fs.addStraightFiber(Vector3(-5, 0, 0), Vector3(0, 1, 0), 3, 3, m);
    fs.addFiber(Vector3(0, 0, 1),
        {{1, 0, 0}, {1, 0.3, 0}, {1, 0.4, 0}, {1, 0.9, 0}, {1, 0.95, 0}},
        {1, 1, 1, 1, 1}, m);
    fs.addFiber(Vector3(0, 5, 0), {{0, 0, 1}, {0, 1, 1}}, {1, 1}, m);
    const double thc = criticalAngle(sigmaU, 1.0, E, d);
    ASSERT_DOUBLE_EQ(thc, 0.2);
    std::vector<double> theta1;
    for (int h = 1; h < 5; ++h)
    {
        theta1.push_back(fs.hingeAngle(1, h));
    }
    ASSERT_GT(theta1[0], thc);
    ASSERT_LT(theta1[1], thc);
    ASSERT_GT(theta1[2], thc);
    ASSERT_LT(theta1[3], thc);
    const Vector3 xh1 = fs.x[fs.hingeBegin(1) + 1];
    const Vector3 xh3 = fs.x[fs.hingeBegin(1) + 3];
    const double theta2 = fs.hingeAngle(2, 1);

    // The same cuts with and without records
    FiberSet plain = fs;
    HingeBreakage brk(1);
    std::vector<HingeCut> cuts;
    EXPECT_EQ(brk.check(fs, 7, &cuts), 3);
    EXPECT_EQ(brk.check(plain, 7), 3);
    EXPECT_EQ(fs.x, plain.x);
    EXPECT_EQ(fs.id, plain.id);
    EXPECT_EQ(fs.segOffset, plain.segOffset);
    ASSERT_EQ(cuts.size(), size_t(3));

    // In the order of the fibers before, hinges ascending
    EXPECT_EQ(cuts[0].parentId, 1);
    EXPECT_EQ(cuts[0].hinge, 1);
    EXPECT_EQ(cuts[1].parentId, 1);
    EXPECT_EQ(cuts[1].hinge, 3);
    EXPECT_EQ(cuts[2].parentId, 2);
    EXPECT_EQ(cuts[2].hinge, 1);
    EXPECT_EQ(cuts[0].theta, theta1[0]);            // the compared values
    EXPECT_EQ(cuts[1].theta, theta1[2]);
    EXPECT_EQ(cuts[2].theta, theta2);
    for (const HingeCut& c : cuts)
    {
        EXPECT_EQ(c.thetaCrit, thc);
        EXPECT_GT(c.theta, c.thetaCrit);
    }
    EXPECT_EQ(cuts[0].x, xh1);
    EXPECT_EQ(cuts[1].x, xh3);

    // Children: the final pieces on either side, which exist; the pieces
    // of fiber 1 are [0], [1 2], [3 4] at fiber indices 1, 2, 3
    ASSERT_EQ(fs.nFibers(), 6);
    EXPECT_EQ(cuts[0].childIds[0], fs.id[1]);
    EXPECT_EQ(cuts[0].childIds[1], fs.id[2]);
    EXPECT_EQ(cuts[1].childIds[0], fs.id[2]);
    EXPECT_EQ(cuts[1].childIds[1], fs.id[3]);
    EXPECT_EQ(cuts[2].childIds[0], fs.id[4]);
    EXPECT_EQ(cuts[2].childIds[1], fs.id[5]);
    EXPECT_EQ(fs.nSegments(2), 2);
    std::set<long> children;
    for (const HingeCut& c : cuts)
    {
        children.insert(c.childIds[0]);
        children.insert(c.childIds[1]);
        EXPECT_NE(c.childIds[0], c.parentId);
    }
    EXPECT_EQ(children.size(), size_t(5));

    // Not a check step: no records
    std::vector<HingeCut> none;
    EXPECT_EQ(HingeBreakage(2).check(fs, 7, &none), 0);
    EXPECT_TRUE(none.empty());
}


TEST(Breakage, FindCutsOfAnyLaw)
{
    // A law that cuts with splitFiber on its own: the records from the
    // pieces, theta_crit not known (NaN)
    const FiberMaterial m{1.0, 1e3, 1e2};
    FiberSet fs;
    fs.addFiber(Vector3(0, 0, 0), {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
        {1, 2, 1}, m, 7);
    fs.addStraightFiber(Vector3(0, 0, 4), Vector3(1, 0, 0), 2, 2, m, 9);
    const std::vector<long> ids = fs.id;
    const std::vector<int> offsets = fs.segOffset;
    const double th2 = fs.hingeAngle(0, 2);
    const Vector3 x2 = fs.x[2];
    fs.splitFiber(0, 2);
    std::vector<HingeCut> cuts;
    EXPECT_EQ(findCuts(ids, offsets, fs, cuts), size_t(1));
    ASSERT_EQ(cuts.size(), size_t(1));
    EXPECT_EQ(cuts[0].parentId, 7);
    EXPECT_EQ(cuts[0].hinge, 2);
    EXPECT_EQ(cuts[0].childIds[0], fs.id[0]);
    EXPECT_EQ(cuts[0].childIds[1], fs.id[1]);
    EXPECT_EQ(cuts[0].theta, th2);
    EXPECT_TRUE(std::isnan(cuts[0].thetaCrit));
    EXPECT_EQ(cuts[0].x, x2);
    // Nothing cut: nothing found; a mismatch is an error
    std::vector<HingeCut> none;
    EXPECT_EQ(findCuts(fs.id, fs.segOffset, fs, none), size_t(0));
    EXPECT_THROW(findCuts({7}, {0, 3}, fs, none), std::invalid_argument);
}
