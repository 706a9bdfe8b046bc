/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The iterated BDF2 scheme (integrate/TimeIntegrator.H BDF2Integrator,
    docs/core-chain.md "Time integration"): second order with steps of
    changing length, robust on a chain bent in 3-D at dt Lambda_max = 18
    and 1800 (shear and still fluid), the Jeffery periods of stiff straight
    chains, planar fibers stay in their plane, and a step that misses its
    tolerance stops with SolveCode::notConverged and the fiber unchanged.
    (Its constant-step order on the flexible chain: Stepper.
    SelfConvergenceOrders.)

\*---------------------------------------------------------------------------*/

#include "integrate/TimeIntegrator.H"
#include "integrate/BendingStability.H"
#include "integrate/Rotation.H"
#include "integrate/JefferyTools.H"
#include "hydrodynamics/BeadChain.H"
#include "flow/AnalyticFlows.H"
#include <gtest/gtest.h>

using namespace fiberCore;
using namespace fiberCoreTest;

namespace
{
    //- 4 segments of length 3 (d = 1), bent in alternating planes by the
    //  hinge angles theta0 (1 + 0.35 (i - 1)): 0.2, 0.27, 0.34 rad for
    //  theta0 = 0.2
    FiberSet bent3d(double E, double theta0)
    {
        std::vector<Vector3> dirs;
        Vector3 p(1, 0, 0);
        for (int i = 0; i < 4; ++i)
        {
            dirs.push_back(p);
            const double th = theta0*(1 + 0.35*i);
            p = rotate(p, th*(i % 2 ? Vector3(0, 0, 1) : Vector3(0, 1, 0)));
        }
        FiberSet fs;
        fs.addFiber(Vector3(0.1, 0.5, 0.2), dirs, std::vector<double>(4, 3.0),
            FiberMaterial{1.0, E, 0});
        return fs;
    }

    struct BentRun
    {
        std::vector<Vector3> x;
        bool ok = true;
        double meanIterations = 0;
    };

    //- bent3d to T = 2 in shear gdot (eta 1) at the step dt
    BentRun runBent
    (
        TimeScheme sc,
        bool implicit,
        double E,
        double theta0,
        double gdot,
        double dt
    )
    {
        SimpleShearFlow shear(gdot, 1.0);
        BeadChain hydro;
        StepperSettings set;
        set.scheme = sc;
        set.bending.implicit = implicit;
        FiberSet fs = bent3d(E, theta0);
        FiberStepper st(hydro, set, 4);
        const int n = int(std::lround(2.0/dt));
        BentRun r;
        for (int k = 0; k < n && r.ok; ++k)
        {
            const SolveStatus s = st.step(fs, shear, k*dt, dt);
            r.ok = s.ok() && s.constraintResidual < 1e-10;
            r.meanIterations += double(s.iterations)/n;
        }
        r.x = fs.x;
        return r;
    }

    double maxDiff(const std::vector<Vector3>& a, const std::vector<Vector3>& b)
    {
        double e = 0;
        for (size_t i = 0; i < a.size(); ++i)
        {
            e = std::max(e, (a[i] - b[i]).norm());
        }
        return e;
    }
}


TEST(Bdf2, VariableCoefficients)
{
    // omega = dt/dtHist: a = omega/(1 + 2 omega), b = (1 + omega)/(1 +
    // 2 omega); 1/3, 2/3 at a constant step; no history: backward Euler
    double a, b;
    BDF2Integrator::coefficients(true, 0.01, 0.01, a, b);
    EXPECT_DOUBLE_EQ(a, 1.0/3);
    EXPECT_DOUBLE_EQ(b, 2.0/3);
    BDF2Integrator::coefficients(true, 0.02, 0.01, a, b);
    EXPECT_DOUBLE_EQ(a, 0.4);
    EXPECT_DOUBLE_EQ(b, 0.6);
    BDF2Integrator::coefficients(false, 0.02, 0.01, a, b);
    EXPECT_EQ(a, 0);
    EXPECT_EQ(b, 1);
    EXPECT_THROW(BDF2Integrator(0, 10), std::invalid_argument);
    EXPECT_THROW(BDF2Integrator(1e-10, 0), std::invalid_argument);
}


namespace
{
    //- The flexible chain of Stepper.SelfConvergenceOrders (bentFiber
    //  there: E/(eta gdot) = 100, shear) to T = 2, steps alternating h and
    //  2h; constantCoefficients: dtHist forgotten before every step (the
    //  constant-step a = 1/3, b = 2/3)
    std::vector<Vector3> alternating(double h, bool constantCoefficients)
    {
        SimpleShearFlow shear(1.0, 1.0);
        BeadChain hydro;
        StepperSettings set;
        set.scheme = TimeScheme::bdf2;
        std::vector<Vector3> dirs{{1, 0.2, 0}, {1, 0, 0.1}, {1, -0.3, 0},
            {0.8, 0.1, -0.2}};
        FiberSet fs;
        fs.addFiber(Vector3(0.1, 0.5, 0.2), dirs, std::vector<double>(4, 3.0),
            FiberMaterial{1.0, 100, 0});
        FiberStepper st(hydro, set, 4);
        const int pairs = int(std::lround(2.0/(3*h)));
        double t = 0;
        for (int n = 0; n < 2*pairs; ++n)
        {
            const double dt = n % 2 ? 2*h : h;
            if (constantCoefficients)
            {
                fs.dtHist[0] = 0;
            }
            EXPECT_TRUE(st.step(fs, shear, t, dt).ok());
            t += dt;
        }
        return fs.x;
    }
}


TEST(Bdf2, VariableStepIsSecondOrder)
{
    // Steps alternating h, 2h (omega = 2, 1/2), T = 2, error against the
    // constant-step BDF2 at 2h/64 (its error ~1e-9, below 1 % of the
    // errors here). With the variable-step coefficients BDF2 stays second
    // order: halving h divides the error by 4 (accepted 3.5..4.5: the
    // O(h^3) rest at these h is a few %, as for the constant step, ratio
    // 4.002); with the constant-step coefficients each step change makes
    // an O(h^2) error in the rate, first order overall (ratio below 2.6)
    // and many times the variable-step error
    std::vector<Vector3> ref;
    {
        SimpleShearFlow shear(1.0, 1.0);
        BeadChain hydro;
        StepperSettings set;
        set.scheme = TimeScheme::bdf2;
        std::vector<Vector3> dirs{{1, 0.2, 0}, {1, 0, 0.1}, {1, -0.3, 0},
            {0.8, 0.1, -0.2}};
        FiberSet fs;
        fs.addFiber(Vector3(0.1, 0.5, 0.2), dirs, std::vector<double>(4, 3.0),
            FiberMaterial{1.0, 100, 0});
        FiberStepper st(hydro, set, 4);
        const double dt = 0.02/64;
        for (int k = 0; k < 6400; ++k)
        {
            ASSERT_TRUE(st.step(fs, shear, k*dt, dt).ok());
        }
        ref = fs.x;
    }
    const double v1 = maxDiff(alternating(0.02/3, false), ref);
    const double v2 = maxDiff(alternating(0.01/3, false), ref);
    const double c1 = maxDiff(alternating(0.02/3, true), ref);
    const double c2 = maxDiff(alternating(0.01/3, true), ref);
    std::printf("alternating h, 2h: variable-step BDF2 %.3e %.3e (ratio "
        "%.3f), constant-step coefficients %.3e %.3e (ratio %.3f)\n",
        v1, v2, v1/v2, c1, c2, c1/c2);
    EXPECT_GT(v1/v2, 3.5);
    EXPECT_LT(v1/v2, 4.5);
    EXPECT_LT(c1/c2, 2.6);
    EXPECT_LT(5*v2, c2);
}


TEST(Bdf2, Bent3DChainStiffShearAndStill)
{
    // The case that defeated AB2 + implicit stabilisation (docs/core-
    // chain.md: errors 1e4 at dt Lambda_max = 1800, 1e3 times IMEX's at
    // 0.003 rad): hinge angles 0.2-0.34 rad (and 0.003-0.005 rad),
    // dt = 0.01, T = 2, dt Lambda_max = 18 and 1800, in shear (gdot 1) and
    // in still fluid. Reference: explicit AB2 at dt Lambda_max = 0.5
    // (stable, resolves the transient). Every step must converge. The
    // large-angle error is that of the unresolved start-up transient (the
    // fiber straightens within the first step); the small-angle one is
    // mostly the second-order error of the flow-driven motion, where the
    // two schemes have different error constants. Bounds: at dt
    // Lambda_max = 18 and large angles BDF2 at most IMEX's error; else at
    // most 2.5 times IMEX's. These are robustness bounds, not derived
    // errors: what they exclude is the instability of the earlier attempt
    // (1e3-1e5 times IMEX's). Measured BDF2/IMEX: 0.63, 0.48 (18), 1.47,
    // 1.02 (1800) at large angles; 2.28, 0.48, 1.49, 0.98 at small ones
    // (shear, still)
    BeadChain hydro;
    const double dt = 0.01;
    const double lamPerE = bendingMaxRate(hydro, 4, 3.0, 1.0, 1.0, 1.0);
    for (double theta0 : {0.2, 0.003})
    {
        for (double dtLam : {18.0, 1800.0})
        {
            for (double gdot : {1.0, 0.0})
            {
                const double E = dtLam/(dt*lamPerE);
                const BentRun ref = runBent(TimeScheme::adamsBashforth2,
                    false, E, theta0, gdot, 0.5/(E*lamPerE));
                const BentRun imex = runBent(TimeScheme::adamsBashforth2,
                    true, E, theta0, gdot, dt);
                const BentRun bdf =
                    runBent(TimeScheme::bdf2, true, E, theta0, gdot, dt);
                ASSERT_TRUE(ref.ok && imex.ok);
                ASSERT_TRUE(bdf.ok) << "dt Lambda " << dtLam << " gdot "
                    << gdot << " theta0 " << theta0;
                const double eI = maxDiff(imex.x, ref.x);
                const double eB = maxDiff(bdf.x, ref.x);
                std::printf("bent 3-D, theta0 %g, dt Lambda_max %g, gdot %g: "
                    "IMEX %.3e, BDF2 %.3e (ratio %.2f, %.2f iterations/step)"
                    "\n", theta0, dtLam, gdot, eI, eB, eB/eI,
                    bdf.meanIterations);
                const bool strict = dtLam < 100 && theta0 > 0.1;
                EXPECT_LE(eB, (strict ? 1.0 : 2.5)*eI);
            }
        }
    }
}


TEST(Bdf2, StiffJefferyPeriods)
{
    // Straight beadChain chains, 8 segments, E/(eta gdot) = 1e9, gdot dt
    // = 0.01: BDF2's local error is (2/9) dt^3 y''' per step, a phase
    // error over a period of at most (2/9)(gdot dt)^2 = 2.2e-5 relative
    // where the rate is largest, and the orientation spends most of the
    // period at rates << gdot (AB2, error constant 5/12: measured 2.7e-6
    // .. 8.3e-6, docs/core-chain.md). Accepted: 1e-5
    BeadChain hydro;
    for (int rp : {10, 20, 40})
    {
        const double Tref = beadPeriod(rp);
        const PeriodRun r = measurePeriod(hydro, rp, 8, 0.01, 1e9, 1.5*Tref,
            TimeScheme::bdf2);
        ASSERT_TRUE(r.ok);
        std::printf("BDF2 beadChain rp %d: T = %.5f ref %.5f rel %.2e "
            "theta %.1e\n", rp, r.period, Tref, r.period/Tref - 1,
            r.maxHingeAngle);
        EXPECT_LT(std::abs(r.period/Tref - 1), 1e-5) << "rp " << rp;
        EXPECT_LT(r.maxResidual, 1e-10);
    }
}


TEST(Bdf2, PlanarFibersStayInPlane)
{
    // A chain bent in the plane z = 0.2 (planar mode, normal z) in shear,
    // flexible (E 100) and stiff (dt Lambda_max 1800): every iterate moves
    // in the plane, so z and p_z stay at their start to round-off
    BeadChain hydro;
    SimpleShearFlow shear(1.0, 1.0);
    for (double E : {100.0, 1e8})
    {
        StepperSettings set;
        set.scheme = TimeScheme::bdf2;
        set.planar = PlanarMode(Vector3(0, 0, 1));
        std::vector<Vector3> dirs{{1, 0.2, 0}, {1, -0.1, 0}, {1, 0.3, 0},
            {0.9, 0, 0}};
        FiberSet fs;
        fs.addFiber(Vector3(0.1, 0.5, 0.2), dirs, std::vector<double>(4, 3.0),
            FiberMaterial{1.0, E, 0});
        FiberStepper st(hydro, set, 4);
        for (int k = 0; k < 200; ++k)
        {
            ASSERT_TRUE(st.step(fs, shear, k*0.01, 0.01).ok());
        }
        for (int h = 0; h < 5; ++h)
        {
            EXPECT_LT(std::abs(fs.x[h].z() - 0.2), 1e-13) << "E " << E;
        }
        for (int i = 0; i < 4; ++i)
        {
            EXPECT_LT(std::abs(fs.p[i].z()), 1e-14) << "E " << E;
        }
    }
}


TEST(Bdf2, UnconvergedStepStopsUnchanged)
{
    // Two iterations allowed on the first step of the stiff bent chain
    // (dt Lambda_max 1800: the large-amplitude first half step needs ~25):
    // the step
    // reports notConverged with its count and last change, and the fiber
    // keeps its hinges and directions
    BeadChain hydro;
    SimpleShearFlow shear(1.0, 1.0);
    const double lamPerE = bendingMaxRate(hydro, 4, 3.0, 1.0, 1.0, 1.0);
    FiberSet fs = bent3d(1800/(0.01*lamPerE), 0.2);
    const FiberSet start = fs;
    const BDF2Integrator tight(1e-10, 2);
    StepperSettings set;
    set.integrator = &tight;
    FiberStepper st(hydro, set, 4);
    const SolveStatus s = st.step(fs, shear, 0, 0.01);
    EXPECT_EQ(s.code, SolveCode::notConverged);
    EXPECT_EQ(s.iterations, 2);
    EXPECT_GT(s.iterationChange, 1e-10);
    EXPECT_EQ(st.failedFiber(), 0);
    EXPECT_EQ(fs.x, start.x);
    EXPECT_EQ(fs.p, start.p);
    EXPECT_FALSE(fs.hasHistory[0]);
}
