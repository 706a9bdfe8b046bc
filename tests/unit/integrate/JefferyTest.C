/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Rigid straight fibers in simple shear (MODEL.md "Jeffery orbits"):
    periods of beadChain and slenderBody, as one segment and as stiff
    multi-segment chains (implicit bending, full assembly/constraint path),
    and the orbit constant of an out-of-plane start.

    Tolerance of the periods: AB2's local error is (5/12) dt^3 y''' per
    step; the orientation rate is at most ~gdot, so the accumulated phase
    error over a period is ~ (5/12)(gdot dt)^2 relative, 4e-5 at
    gdot dt = 0.01 (1.7e-4 at 0.02); the linear interpolation of the
    crossing times adds O(dt^2) absolute (< 1e-4). Tolerance: 1e-3
    relative. A stiff chain (E/(eta gdot) = 1e9 in these units) bends by
    < 1e-4 rad, which shifts the period by O(theta^2), far below that.

\*---------------------------------------------------------------------------*/

#include "integrate/JefferyTools.H"
#include "hydrodynamics/BeadChain.H"
#include "hydrodynamics/SlenderBody.H"
#include <gtest/gtest.h>

using namespace fiberCore;
using namespace fiberCoreTest;

namespace
{
    const double stiffE = 1e9;
    const double periodTol = 1e-3;
}


TEST(Jeffery, BeadChainReferencePeriods)
{
    // The dissertation's Table 1 values, MODEL.md (4 significant digits)
    EXPECT_NEAR(beadPeriod(10), 45.53, 5e-3);
    EXPECT_NEAR(beadPeriod(20), 89.41, 5e-3);
    EXPECT_NEAR(beadPeriod(30), 133.66, 5e-3);
    EXPECT_NEAR(beadPeriod(40), 177.99, 5e-3);
}


TEST(Jeffery, BeadChainOneRigidSegment)
{
    BeadChain hydro;
    for (int rp : {10, 20, 30, 40})
    {
        const double Tref = beadPeriod(rp);
        const PeriodRun r = measurePeriod(hydro, rp, 1, 0.01, stiffE, Tref);
        ASSERT_TRUE(r.ok);
        EXPECT_NEAR(r.period/Tref - 1, 0, periodTol) << "rp " << rp
            << " T " << r.period << " ref " << Tref;
        EXPECT_LT(r.maxResidual, 1e-10);
        RecordProperty("bead1_rp" + std::to_string(rp), std::to_string(r.period));
    }
}


TEST(Jeffery, BeadChainStiffEightSegments)
{
    BeadChain hydro;
    for (int rp : {10, 20, 30, 40})
    {
        const double Tref = beadPeriod(rp);
        const PeriodRun r = measurePeriod(hydro, rp, 8, 0.01, stiffE, Tref);
        ASSERT_TRUE(r.ok);
        EXPECT_NEAR(r.period/Tref - 1, 0, periodTol) << "rp " << rp
            << " T " << r.period << " ref " << Tref;
        EXPECT_LT(r.maxResidual, 1e-10);
        EXPECT_LT(r.maxHingeAngle, 1e-4);
        std::printf("beadChain rp %d 8 seg: T = %.4f ref %.4f rel %.2e "
            "theta %.1e\n", rp, r.period, Tref, r.period/Tref - 1,
            r.maxHingeAngle);
    }
}


TEST(Jeffery, SlenderBodyStiffChainCox)
{
    SlenderBody hydro;
    for (int rp : {5, 10, 20, 50, 100})
    {
        const double Tref = jefferyPeriod(SlenderBody::coxRe(rp));
        const int nSeg = rp < 20 ? 4 : 8;
        const PeriodRun r = measurePeriod(hydro, rp, nSeg, 0.02, stiffE, Tref);
        ASSERT_TRUE(r.ok);
        EXPECT_NEAR(r.period/Tref - 1, 0, periodTol) << "rp " << rp
            << " T " << r.period << " ref " << Tref;
        EXPECT_LT(r.maxResidual, 1e-10);
        std::printf("slenderBody rp %d %d seg: T = %.4f ref %.4f rel %.2e\n",
            rp, nSeg, r.period, Tref, r.period/Tref - 1);
    }
}


TEST(Jeffery, SlenderBodyOneSegment)
{
    SlenderBody hydro;
    for (int rp : {5, 100})
    {
        const double Tref = jefferyPeriod(SlenderBody::coxRe(rp));
        const PeriodRun r = measurePeriod(hydro, rp, 1, 0.02, stiffE, Tref);
        ASSERT_TRUE(r.ok);
        EXPECT_NEAR(r.period/Tref - 1, 0, periodTol) << "rp " << rp;
    }
}


namespace
{
    //- Max relative drift of the orbit constant over one period, for a
    //  stiff 4-segment chain started at th = 45 deg, ph = 30 deg
    void orbitDrift
    (
        const HydrodynamicModel& hydro,
        double rp,
        double reOwn,
        double reOther,
        double& driftOwn,
        double& driftOther
    )
    {
        SimpleShearFlow shear(1.0, 1.0);
        StepperSettings set;
        FiberSet fs;
        const Vector3 p0(std::sin(M_PI/4)*std::cos(M_PI/6),
            std::sin(M_PI/4)*std::sin(M_PI/6), std::cos(M_PI/4));
        fs.addStraightFiber(Vector3::Zero(), p0, rp, 4,
            FiberMaterial{1.0, stiffE, 0});
        FiberStepper stepper(hydro, set, 4);
        const double C0own = orbitConstant(p0, reOwn);
        const double C0other = orbitConstant(p0, reOther);
        driftOwn = 0;
        driftOther = 0;
        const double dt = 0.01;
        const double T = jefferyPeriod(reOwn);
        for (double t = 0; t < T; t += dt)
        {
            ASSERT_TRUE(stepper.step(fs, shear, t, dt).ok());
            driftOwn = std::max(driftOwn,
                std::abs(orbitConstant(fs.p[0], reOwn)/C0own - 1));
            driftOther = std::max(driftOther,
                std::abs(orbitConstant(fs.p[0], reOther)/C0other - 1));
        }
    }
}


TEST(Jeffery, OrbitConstantMatchesOwnRe)
{
    // Regression guard: this test caught the spin instability of the
    // non-symmetric implicit bending Jacobian (bending/HingeBending.H).
    // C is conserved by Jeffery's equation with the model's re; AB2 at
    // gdot dt = 0.01 changes it by O(dt^2) per period relative: tolerance
    // 1e-3 as for the periods. With the other model's re it must drift by
    // far more (that is what "matches its own re" means).
    // rp 10: beadChain re = sqrt(101/2) = 7.11, Cox re = 8.17
    const double rp = 10;
    const double reBead = std::sqrt((10.0*10 + 1)/2);
    const double reCox = SlenderBody::coxRe(rp);

    BeadChain bead;
    double own, other;
    orbitDrift(bead, rp, reBead, reCox, own, other);
    EXPECT_LT(own, 1e-3);
    EXPECT_GT(other, 1e-2);
    std::printf("beadChain C drift own re %.2e, Cox re %.2e\n", own, other);

    SlenderBody sb;
    orbitDrift(sb, rp, reCox, reBead, own, other);
    EXPECT_LT(own, 1e-3);
    EXPECT_GT(other, 1e-2);
    std::printf("slenderBody C drift own re %.2e, bead re %.2e\n", own, other);
}



TEST(Jeffery, FlexibleSlenderFiberStaysSane)
{
    // Not covered by the calibration: a flexible slenderBody fiber above
    // the Forgacs-Mason threshold, (eta gdot)_crit ~ E (ln 2rp - 1.75)/(2 rp^4)
    // = 1e3*1.94/(2*1.6e5) = 6e-3 << 1 here, over half a period (AB2 +
    // implicit bending): it must bend visibly, stay finite, keep |p| = 1
    // and its segment lengths, and its end-to-end distance <= L.
    SlenderBody hydro;
    SimpleShearFlow shear(1.0, 1.0);
    StepperSettings set;
    FiberSet fs;
    const double rp = 20;
    const Vector3 p0 = Vector3(1, 0.05, 0.02).normalized();
    fs.addStraightFiber(Vector3::Zero(), p0, rp, 8, FiberMaterial{1.0, 1e3, 0});
    FiberStepper st(hydro, set, 8);
    double maxAngle = 0;
    const double dt = 0.01;
    for (double t = 0; t < 0.5*jefferyPeriod(SlenderBody::coxRe(rp)); t += dt)
    {
        const SolveStatus s = st.step(fs, shear, t, dt);
        ASSERT_TRUE(s.ok()) << s.message();
        for (int h = 1; h < 8; ++h)
        {
            maxAngle = std::max(maxAngle, fs.hingeAngle(0, h));
        }
    }
    for (int i = 0; i < 8; ++i)
    {
        EXPECT_LT(std::abs(fs.p[i].norm() - 1), 1e-13);
        EXPECT_NEAR((fs.x[i + 1] - fs.x[i]).norm(), rp/8, 1e-12);
    }
    EXPECT_LE((fs.x[8] - fs.x[0]).norm(), rp*(1 + 1e-14));
    EXPECT_GT(maxAngle, 1e-2);
    std::printf("flexible slenderBody rp 20: max hinge angle %.3f rad\n",
        maxAngle);
}
