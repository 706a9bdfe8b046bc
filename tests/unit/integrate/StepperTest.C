/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Time integration (MODEL.md "Time integration"): Rodrigues keeps
    |p| = 1; chains never stretch; hinges rebuilt from the first hinge agree
    with integrating every hinge's own velocity to the integrator's order;
    AB2's first step is Euler and its history is stored in the state;
    residual after every solve.

\*---------------------------------------------------------------------------*/

#include "integrate/FiberStepper.H"
#include "integrate/Rotation.H"
#include "hydrodynamics/BeadChain.H"
#include "hydrodynamics/SlenderBody.H"
#include "flow/AnalyticFlows.H"
#include <gtest/gtest.h>
#include <random>

using namespace fiberCore;

TEST(Rotation, RodriguesExactAndUnitNorm)
{
    // Exact quarter turn
    const Vector3 q = rotate(Vector3(1, 0, 0), Vector3(0, 0, M_PI/2));
    EXPECT_LT((q - Vector3(0, 1, 0)).norm(), 1e-15);
    // 1e5 random rotations: |p| stays 1 to round-off, a random walk of
    // ~1e-16 per step gives ~ sqrt(1e5) 1e-16 = 3e-14; bound 1e-12
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> U(-1, 1);
    Vector3 p(0, 0, 1);
    for (int k = 0; k < 100000; ++k)
    {
        p = rotate(p, 0.3*Vector3(U(rng), U(rng), U(rng)));
    }
    EXPECT_LT(std::abs(p.norm() - 1), 1e-12);
}


namespace
{
    FiberSet bentFiber(double E)
    {
        std::vector<Vector3> dirs{{1, 0.2, 0}, {1, 0, 0.1}, {1, -0.3, 0},
            {0.8, 0.1, -0.2}};
        FiberSet fs;
        fs.addFiber(Vector3(0.1, 0.5, 0.2), dirs, std::vector<double>(4, 3.0),
            FiberMaterial{1.0, E, 0});
        return fs;
    }

    //- Max hinge distance at T between (A) the stepper (rebuilt hinges)
    //  and (B) every hinge moved by its own velocity, same scheme
    double rebuildVersusDirect(TimeScheme scheme, double dt, double T)
    {
        SimpleShearFlow shear(1.0, 1.0);
        BeadChain hydro;
        StepperSettings set;
        set.scheme = scheme;
        set.bending.implicit = false;
        const double E = 100;
        FiberSet A = bentFiber(E);
        FiberStepper stepper(hydro, set, 4);

        std::vector<Vector3> xB(A.x.begin(), A.x.end());
        std::vector<Vector3> uOld(5), u(5), v(4), w(4);
        FiberStepper rates(hydro, set, 4);
        const int nSteps = int(std::lround(T/dt));
        for (int n = 0; n < nSteps; ++n)
        {
            const double t = n*dt;
            EXPECT_TRUE(stepper.step(A, shear, t, dt).ok());

            // B: the chain defined by its hinges
            std::vector<Vector3> dirs(4);
            std::vector<double> ls(4);
            for (int i = 0; i < 4; ++i)
            {
                dirs[i] = xB[i + 1] - xB[i];
                ls[i] = dirs[i].norm();
            }
            FiberSet B;
            B.addFiber(xB[0], dirs, ls, FiberMaterial{1.0, E, 0});
            const SolveStatus st = rates.solveRates(B, 0, shear, t, nullptr,
                FiberStepper::Parts(), v.data(), w.data());
            EXPECT_LT(st.constraintResidual, 1e-10);
            for (int i = 0; i < 4; ++i)
            {
                u[i] = v[i];
            }
            u[4] = v[3] + w[3].cross(ls[3]*B.p[3]);
            for (int i = 0; i < 5; ++i)
            {
                const bool ab2 = scheme == TimeScheme::adamsBashforth2 && n > 0;
                xB[i] += dt*(ab2 ? Vector3(1.5*u[i] - 0.5*uOld[i]) : u[i]);
                uOld[i] = u[i];
            }
        }
        double err = 0;
        for (int i = 0; i < 5; ++i)
        {
            err = std::max(err, (A.x[i] - xB[i]).norm());
        }
        // A never stretches
        for (int i = 0; i < 4; ++i)
        {
            EXPECT_NEAR((A.x[i + 1] - A.x[i]).norm(), 3.0, 1e-12);
            EXPECT_EQ(A.l[i], 3.0);
        }
        return err;
    }
}


TEST(Stepper, RebuiltHingesMatchDirectIntegrationEulerOrder1)
{
    // Both are consistent first-order schemes for the same ODE, so their
    // difference at fixed T is O(dt): halving dt must halve it (ratio 2;
    // accepted 1.7..2.3 since the O(dt^2) remainder is ~10% at these dt)
    const double e1 = rebuildVersusDirect(TimeScheme::euler, 0.02, 2.0);
    const double e2 = rebuildVersusDirect(TimeScheme::euler, 0.01, 2.0);
    const double e3 = rebuildVersusDirect(TimeScheme::euler, 0.005, 2.0);
    std::printf("Euler: diff %.3e %.3e %.3e ratios %.3f %.3f\n",
        e1, e2, e3, e1/e2, e2/e3);
    EXPECT_GT(e2/e3, 1.7);
    EXPECT_LT(e2/e3, 2.3);
    EXPECT_LT(e3, 1e-2);
}


TEST(Stepper, RebuiltHingesMatchDirectIntegrationAB2Order2)
{
    // Second order: ratio 4 on halving dt (accepted 3.4..4.6)
    const double e1 = rebuildVersusDirect(TimeScheme::adamsBashforth2, 0.02, 2.0);
    const double e2 = rebuildVersusDirect(TimeScheme::adamsBashforth2, 0.01, 2.0);
    const double e3 = rebuildVersusDirect(TimeScheme::adamsBashforth2, 0.005, 2.0);
    std::printf("AB2: diff %.3e %.3e %.3e ratios %.3f %.3f\n",
        e1, e2, e3, e1/e2, e2/e3);
    EXPECT_GT(e2/e3, 3.4);
    EXPECT_LT(e2/e3, 4.6);
    EXPECT_LT(e3, 1e-3);
}


TEST(Stepper, AB2FirstStepIsEulerAndHistoryStored)
{
    SimpleShearFlow shear(1.0, 1.0);
    SlenderBody hydro;
    StepperSettings eu;
    eu.scheme = TimeScheme::euler;
    eu.bending.implicit = false;
    StepperSettings ab = eu;
    ab.scheme = TimeScheme::adamsBashforth2;
    FiberSet A = bentFiber(100), B = bentFiber(100);
    FiberStepper se(hydro, eu, 4), sa(hydro, ab, 4);
    ASSERT_TRUE(se.step(A, shear, 0, 0.05).ok());
    ASSERT_TRUE(sa.step(B, shear, 0, 0.05).ok());
    for (int i = 0; i < 5; ++i)
    {
        EXPECT_EQ(A.x[i], B.x[i]);
    }
    EXPECT_EQ(B.hasHistory[0], 1);
    for (int i = 0; i < 4; ++i)
    {
        EXPECT_EQ(B.vHist[i], B.v[i]);    // first step: used rate = history
        EXPECT_EQ(B.wHist[i], B.w[i]);
    }
    // Second step differs (AB2 extrapolates)
    ASSERT_TRUE(se.step(A, shear, 0.05, 0.05).ok());
    ASSERT_TRUE(sa.step(B, shear, 0.05, 0.05).ok());
    EXPECT_GT((A.x[4] - B.x[4]).norm(), 1e-8);
}


TEST(Stepper, ConstraintResidualEverySolveAllSchemes)
{
    SimpleShearFlow shear(1.0, 1.0);
    BeadChain bead;
    SlenderBody slender;
    for (const HydrodynamicModel* hydro :
        {static_cast<const HydrodynamicModel*>(&bead),
         static_cast<const HydrodynamicModel*>(&slender)})
    {
        for (TimeScheme sc : {TimeScheme::euler, TimeScheme::adamsBashforth2})
        {
            for (bool imp : {false, true})
            {
                StepperSettings set;
                set.scheme = sc;
                set.bending.implicit = imp;
                FiberSet fs = bentFiber(100);
                fs.addStraightFiber(Vector3(0, 3, 0), Vector3(0, 1, 1), 30, 10,
                    FiberMaterial{1.0, 1e4, 0});
                FiberStepper st(*hydro, set, 4);
                for (int n = 0; n < 200; ++n)
                {
                    const SolveStatus s = st.step(fs, shear, n*0.01, 0.01);
                    ASSERT_TRUE(s.ok()) << s.message();
                    ASSERT_LT(st.maxConstraintResidual(), 1e-10);
                }
            }
        }
    }
}


namespace
{
    std::vector<Vector3> flexibleRun(TimeScheme sc, bool implicit, double dt)
    {
        SimpleShearFlow shear(1.0, 1.0);
        BeadChain hydro;
        StepperSettings set;
        set.scheme = sc;
        set.bending.implicit = implicit;
        FiberSet fs = bentFiber(100);
        FiberStepper st(hydro, set, 4);
        const int n = int(std::lround(2.0/dt));
        for (int k = 0; k < n; ++k)
        {
            EXPECT_TRUE(st.step(fs, shear, k*dt, dt).ok());
        }
        return fs.x;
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


TEST(Stepper, SelfConvergenceOrders)
{
    // Flexible 4-segment chain in shear (E/(eta gdot) = 100, lambda dt ~
    // 3e-3: not stiff), error at T = 2 against dt/64. Expected orders:
    // explicit Euler 1, explicit AB2 2, implicit bending 1 for both
    // schemes (backward Euler on the bending part, symmetrised Jacobian;
    // see docs/core-chain.md); the iterated BDF2 2 (moments at the new
    // state, solved to 1e-10 rad per step). Ratio on halving: order 1 -> 2
    // (accepted 1.8..2.3), order 2 -> 4 (3.5..4.5: the O(dt^3) rest at
    // these dt, lambda dt ~ 3e-3 and gdot dt 0.01, is a few %).
    struct Case { TimeScheme sc; bool imp; double lo, hi; const char* name; };
    const Case cases[] =
    {
        {TimeScheme::euler, false, 1.8, 2.3, "Euler explicit"},
        {TimeScheme::adamsBashforth2, false, 3.5, 4.5, "AB2 explicit"},
        {TimeScheme::euler, true, 1.8, 2.3, "Euler implicit"},
        {TimeScheme::adamsBashforth2, true, 1.8, 2.3, "AB2 implicit"},
        {TimeScheme::bdf2, true, 3.5, 4.5, "BDF2 (iterated)"}
    };
    for (const Case& c : cases)
    {
        const std::vector<Vector3> ref = flexibleRun(c.sc, c.imp, 0.02/64);
        const double e1 = maxDiff(flexibleRun(c.sc, c.imp, 0.01), ref);
        const double e2 = maxDiff(flexibleRun(c.sc, c.imp, 0.005), ref);
        std::printf("%s: error %.3e %.3e ratio %.3f\n", c.name, e1, e2, e1/e2);
        EXPECT_GT(e1/e2, c.lo) << c.name;
        EXPECT_LT(e1/e2, c.hi) << c.name;
    }
}


TEST(Stepper, StepFiberEqualsStep)
{
    // stepFiber on each fiber is exactly one iteration of step()
    SimpleShearFlow shear(1.0, 1.0);
    SlenderBody hydro;
    StepperSettings set;
    FiberSet A = bentFiber(100);
    A.addStraightFiber(Vector3(0, 3, 0), Vector3(0, 1, 1), 30, 10,
        FiberMaterial{1.0, 1e4, 0});
    FiberSet B = A;
    FiberStepper sa(hydro, set, 4), sb(hydro, set, 4);
    for (int n = 0; n < 5; ++n)
    {
        ASSERT_TRUE(sa.step(A, shear, n*0.01, 0.01).ok());
        for (int f = 0; f < B.nFibers(); ++f)
        {
            ASSERT_TRUE(sb.stepFiber(B, f, shear, n*0.01, 0.01).ok());
        }
    }
    EXPECT_EQ(A.x, B.x);
    EXPECT_EQ(A.p, B.p);
    EXPECT_EQ(A.vHist, B.vHist);
}


TEST(Stepper, UniformAndRigidRotationOverManySteps)
{
    // Uniform flow: after n AB2 steps every hinge moved by U t, directions
    // unchanged (exact up to round-off: the rates are exactly U and 0).
    // Rigid rotation: w = Omega constant, so Rodrigues rotates every p by
    // exactly Omega t (round-off only), bent shape preserved. Bending off:
    // with springs the bent fiber would (correctly) straighten.
    BeadChain hydro;
    StepperSettings set;
    set.bending.active = false;
    const Vector3 U(0.1, -0.2, 0.3);
    UniformFlow uni(U, 2.0);
    FiberSet fs = bentFiber(100);
    const FiberSet start = fs;
    FiberStepper st(hydro, set, 4);
    const int n = 200;
    const double dt = 0.01;
    for (int k = 0; k < n; ++k)
    {
        ASSERT_TRUE(st.step(fs, uni, k*dt, dt).ok());
    }
    for (int i = 0; i < 5; ++i)
    {
        EXPECT_LT((fs.x[i] - start.x[i] - n*dt*U).norm(), 1e-12);
    }
    for (int i = 0; i < 4; ++i)
    {
        EXPECT_LT((fs.p[i] - start.p[i]).norm(), 1e-13);
    }

    const Vector3 Om(0, 0.3, 0.4);
    RigidRotationFlow rot(Om, 2.0);
    FiberSet fr = bentFiber(100);
    FiberStepper sr(hydro, set, 4);
    for (int k = 0; k < n; ++k)
    {
        ASSERT_TRUE(sr.step(fr, rot, k*dt, dt).ok());
    }
    for (int i = 0; i < 4; ++i)
    {
        EXPECT_LT((fr.p[i] - rotate(start.p[i], n*dt*Om)).norm(), 1e-12);
        EXPECT_LT((fr.w[i] - Om).norm(), 1e-12);
    }
    for (int h = 1; h < 4; ++h)
    {
        EXPECT_NEAR(fr.hingeAngle(0, h), start.hingeAngle(0, h), 1e-12);
    }
}


namespace
{
    //- One rigid rod (rp 10, one segment, slenderBody: Jeffery with Cox's
    //  re exactly) from 45 degrees in the shear plane to t = 6, steps
    //  alternating h and 2h; constantCoefficients forgets the step ratio
    //  (dtHist 0 before every step: the constant-step AB2 of before).
    //  Error: the largest distance of p from the exact Jeffery direction
    //  over the steps (the exact one by RK4 with 1e-4: error 1e-15)
    double alternatingStepsError(double h, bool constantCoefficients)
    {
        SimpleShearFlow shear(1.0, 1.0);
        SlenderBody hydro;
        StepperSettings set;
        set.scheme = TimeScheme::adamsBashforth2;
        FiberSet fs;
        const Vector3 p0 = Vector3(1, 1, 0).normalized();
        fs.addStraightFiber(Vector3::Zero(), p0, 10, 1, FiberMaterial{1.0, 1e9, 0});
        FiberStepper stepper(hydro, set, 1);
        const double re = SlenderBody::coxRe(10);
        const double lam = (re*re - 1)/(re*re + 1);
        auto jeff = [lam](const Vector3& p)
        {
            const Vector3 Lp(p.y(), 0, 0);                     // L p, L = e_x e_y
            const Vector3 LTp(0, p.x(), 0);
            const Vector3 Wp = 0.5*(Lp - LTp), Dp = 0.5*(Lp + LTp);
            return Vector3(Wp + lam*(Dp - p.dot(Dp)*p));
        };
        Vector3 pe = p0;
        double t = 0, te = 0, err = 0;
        for (int n = 0; t < 6 - 1e-12; ++n)
        {
            const double dt = n % 2 ? 2*h : h;
            if (constantCoefficients)
            {
                fs.dtHist[0] = 0;
            }
            EXPECT_TRUE(stepper.step(fs, shear, t, dt).ok());
            t += dt;
            for (; te < t - 1e-13; te += 1e-4)                 // exact to t
            {
                const double k = std::min(1e-4, t - te);
                const Vector3 k1 = jeff(pe), k2 = jeff(pe + 0.5*k*k1);
                const Vector3 k3 = jeff(pe + 0.5*k*k2), k4 = jeff(pe + k*k3);
                pe = (pe + k/6*(k1 + 2*k2 + 2*k3 + k4)).normalized();
                if (k < 1e-4)
                {
                    te = t - 1e-4;
                }
            }
            err = std::max(err, (fs.p[0] - pe).norm());
        }
        return err;
    }
}


TEST(Stepper, VariableStepAB2IsSecondOrder)
{
    // Steps alternating h, 2h (ratios q = 2, 1/2). With the variable-step
    // coefficients (1 + q/2, -q/2) AB2 stays second order: halving h
    // divides the error by 4 (accepted 3.4..4.6, the O(h^3) rest at these
    // h is below 10 %); with the constant-step coefficients (3/2, -1/2)
    // each step makes an O(h^2) error in the integral of the rate line, so
    // the global error is first order (ratio below 2.6) and, at the finest
    // h, many times the variable-step one
    const double v1 = alternatingStepsError(0.02, false);
    const double v2 = alternatingStepsError(0.01, false);
    const double c1 = alternatingStepsError(0.02, true);
    const double c2 = alternatingStepsError(0.01, true);
    std::printf("alternating h, 2h: variable-step AB2 %.3e %.3e (ratio %.3f), "
        "constant-step coefficients %.3e %.3e (ratio %.3f)\n",
        v1, v2, v1/v2, c1, c2, c1/c2);
    EXPECT_GT(v1/v2, 3.4);
    EXPECT_LT(v1/v2, 4.6);
    EXPECT_LT(c1/c2, 2.6);
    EXPECT_LT(5*v2, c2);
}
