/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Hinge springs (MODEL.md "Bending"): moment magnitude E I theta/l_h and
    theta -> 0; straightening of a bent fiber at the rate of the linear
    analysis; explicit stability limit (stable at 0.9x, unstable at 1.1x
    with the highest mode perturbed); implicit stable at 100x.

    Linear analysis of a symmetric V of two segments (length l each,
    hinge angle theta, quiescent fluid): by symmetry the hinge moves
    sideways with v_h and the two arms rotate by -+omega; zero total
    force fixes v_h, the torque about the hinge is -R omega with
      beadChain  (n = l/d beads/segment, s_j = (j-1/2) d):
        R = xi (sum s^2 - (sum s)^2/n) + n beta = 2 pi eta a^3 n (n^2 + 3)
      slenderBody: R = zetaPerp l^3/12 + beta_i,
        beta_i = zetaPerp l L^2/(6 (re^2 - 1)), L = 2 l,
    and k theta = R omega, dtheta/dt = -2 omega: theta decays at
    lambda = 2 k/R, k = E I/l (l_h = l).

\*---------------------------------------------------------------------------*/

#include "bending/HingeBending.H"
#include "integrate/BendingStability.H"
#include "hydrodynamics/BeadChain.H"
#include "hydrodynamics/SlenderBody.H"
#include "flow/AnalyticFlows.H"
#include <gtest/gtest.h>

using namespace fiberCore;

TEST(HingeMoment, MagnitudeAndSmallAngle)
{
    const double EI = 2.5, lh = 0.7;
    const Vector3 p0(1, 0, 0);
    for (double th : {0.0, 1e-12, 1e-6, 1e-4, 0.1, 1.0, 3.0})
    {
        const Vector3 p1(std::cos(th), std::sin(th), 0);
        const Vector3 M = hingeMoment(p0, p1, EI, lh);
        ASSERT_TRUE(M.allFinite());
        // |M| = EI theta/lh; relative 1e-13 (series below 1e-4 has
        // truncation 7 theta^4/360 < 2e-18; atan2/sin rounding ~1e-16)
        EXPECT_NEAR(M.norm(), EI*th/lh, 1e-13*EI*std::max(th, 1e-300)/lh);
        if (th > 0)
        {
            // Restoring: about -z, rotates p1 back towards p0
            EXPECT_LT(M.z(), 0);
        }
    }
}


namespace
{
    double vRate(const HydrodynamicModel& hydro, double l, double d,
        double E, double eta)
    {
        const double a = 0.5*d;
        const double k = E*M_PI*std::pow(d, 4)/64/l;
        if (std::string(hydro.name()) == "beadChain")
        {
            const double n = l/d;
            return k/(M_PI*eta*a*a*a*n*(n*n + 3));
        }
        const double L = 2*l;
        const double rp = L/d;
        const double zp = 4*M_PI*eta/(std::log(2*rp) + 0.5);
        const double re = SlenderBody::coxRe(rp);
        const double R = zp*l*l*l/12 + zp*l*L*L/(6*(re*re - 1));
        return 2*k/R;
    }

    //- Hinge angle after n steps of a V started at theta0
    double runV(const HydrodynamicModel& hydro, double l, double d, double E,
        double eta, double theta0, TimeScheme sc, bool implicit, double dt,
        int n)
    {
        UniformFlow still(Vector3::Zero(), eta);
        StepperSettings set;
        set.scheme = sc;
        set.bending.implicit = implicit;
        FiberSet fs;
        fs.addFiber(Vector3::Zero(),
            {Vector3(1, 0, 0), Vector3(std::cos(theta0), std::sin(theta0), 0)},
            {l, l}, FiberMaterial{d, E, 0});
        FiberStepper st(hydro, set, 2);
        for (int k = 0; k < n; ++k)
        {
            EXPECT_TRUE(st.step(fs, still, k*dt, dt).ok());
        }
        return fs.hingeAngle(0, 1);
    }

    //- Zigzag chain (highest mode), returns max angle after n steps
    double runZigzag(const HydrodynamicModel& hydro, int N, double l,
        double d, double E, double eta, double theta0, TimeScheme sc,
        bool implicit, double dt, int n, double* maxSeen)
    {
        UniformFlow still(Vector3::Zero(), eta);
        StepperSettings set;
        set.scheme = sc;
        set.bending.implicit = implicit;
        std::vector<Vector3> dirs(N);
        for (int i = 0; i < N; ++i)
        {
            const double phi = (i % 2) ? theta0 : 0.0;
            dirs[i] = Vector3(std::cos(phi), std::sin(phi), 0);
        }
        FiberSet fs;
        fs.addFiber(Vector3::Zero(), dirs, std::vector<double>(N, l),
            FiberMaterial{d, E, 0});
        FiberStepper st(hydro, set, N);
        *maxSeen = 0;
        double th = 0;
        for (int k = 0; k < n; ++k)
        {
            EXPECT_TRUE(st.step(fs, still, k*dt, dt).ok());
            th = 0;
            for (int h = 1; h < N; ++h)
            {
                th = std::max(th, fs.hingeAngle(0, h));
            }
            *maxSeen = std::max(*maxSeen, th);
        }
        return th;
    }
}


TEST(Bending, LinearAnalysisMatchesClosedFormTwoSegments)
{
    // bendingMaxRate builds G from solves with 1e-7 rad bends: linear to
    // O(theta^2) = 1e-14, rounding ~1e-16/1e-7 = 1e-9; tolerance 1e-7
    BeadChain bead;
    SlenderBody sb;
    const double d = 15e-6, l = 4*d, E = 72e9, eta = 100;
    for (const HydrodynamicModel* h :
        {static_cast<const HydrodynamicModel*>(&bead),
         static_cast<const HydrodynamicModel*>(&sb)})
    {
        const double lam = vRate(*h, l, d, E, eta);
        EXPECT_NEAR(bendingMaxRate(*h, 2, l, d, E, eta)/lam, 1.0, 1e-7)
            << h->name();
    }
}


TEST(Bending, StraighteningRateExplicitAndImplicitEuler)
{
    // The discrete linear V-map is theta_{n+1} = (1 - lambda dt) theta_n
    // (explicit) or theta_n/(1 + lambda dt) (implicit, linearised);
    // theta0 = 1e-3 makes the nonlinear terms O(theta^2) = 1e-6 relative
    // per unit of lambda t: tolerance 1e-5 on theta_n/theta_0 after
    // lambda t = 1 (the Euler error vs exp(-lambda t), 5e-3 at
    // lambda dt = 0.01, is NOT in the tolerance: we compare with the map)
    BeadChain bead;
    SlenderBody sb;
    const double d = 1.0, l = 5.0, E = 1e3, eta = 1.0, th0 = 1e-3;
    for (const HydrodynamicModel* h :
        {static_cast<const HydrodynamicModel*>(&bead),
         static_cast<const HydrodynamicModel*>(&sb)})
    {
        const double lam = vRate(*h, l, d, E, eta);
        const double dt = 0.01/lam;
        const int n = 100;
        const double te = runV(*h, l, d, E, eta, th0, TimeScheme::euler,
            false, dt, n);
        EXPECT_NEAR(te/th0/std::pow(1 - lam*dt, n), 1.0, 1e-5) << h->name();
        const double ti = runV(*h, l, d, E, eta, th0, TimeScheme::euler,
            true, dt, n);
        EXPECT_NEAR(ti/th0*std::pow(1 + lam*dt, n), 1.0, 1e-5) << h->name();
        // And both approximate exp(-1) to the Euler error ~ lambda dt/2
        EXPECT_NEAR(te/th0, std::exp(-1.0), 0.01*std::exp(-1.0));
        std::printf("%s: lambda %.6e, explicit %.6f implicit %.6f "
            "exp(-1) %.6f\n", h->name(), lam, te/th0, ti/th0, std::exp(-1.0));
    }
}


TEST(Bending, ExplicitLimitHighestMode)
{
    // Zigzag start (overlaps the highest mode); 0.9x: every mode has
    // |amplification| < 1 (Euler |1 - 1.8| = 0.8, AB2 0.87), 1.1x: the
    // highest has 1.2 (Euler) / 1.135 (AB2): after 120 steps growth
    // > 1e6 vs decay < 1e-5. Checked: grows > 1e3, decays < 1.
    BeadChain bead;
    SlenderBody sb;
    const int N = 8;
    const double d = 15e-6, l = 5*d, E = 72e9, eta = 100, th0 = 1e-9;
    for (const HydrodynamicModel* h :
        {static_cast<const HydrodynamicModel*>(&bead),
         static_cast<const HydrodynamicModel*>(&sb)})
    {
        for (TimeScheme sc : {TimeScheme::euler, TimeScheme::adamsBashforth2})
        {
            const double dtc = bendingStableDt(*h, N, l, d, E, eta, sc);
            double mx;
            const double stable = runZigzag(*h, N, l, d, E, eta, th0, sc,
                false, 0.9*dtc, 120, &mx);
            EXPECT_LT(stable, th0) << h->name();
            const double unstable = runZigzag(*h, N, l, d, E, eta, th0, sc,
                false, 1.1*dtc, 120, &mx);
            EXPECT_GT(unstable, 1e3*th0) << h->name();
            // Implicit at 100x: decays monotonically (never above start)
            const double imp = runZigzag(*h, N, l, d, E, eta, th0, sc, true,
                100*dtc, 120, &mx);
            EXPECT_LT(imp, 1e-3*th0) << h->name();
            EXPECT_LE(mx, 1.01*th0) << h->name();
            const double C = dtc*E*std::pow(d, 4)/(eta*std::pow(l, 4));
            std::printf("%s %s N %d l/d 5: dt_crit %.4e s, C %.4f; "
                "0.9x %.2e 1.1x %.2e 100x implicit %.2e\n", h->name(),
                sc == TimeScheme::euler ? "euler" : "AB2", N, dtc, C,
                stable/th0, unstable/th0, imp/th0);
        }
    }
}


TEST(Bending, StableDtScalesAsEtaLfourOverEDfour)
{
    // dt_crit = C(model, N, l/d) eta l^4/(E d^4): exact in eta and E
    // (linear system), and d drops out at fixed l/d (Stokes scaling):
    // to rounding, 1e-9
    BeadChain bead;
    SlenderBody sb;
    for (const HydrodynamicModel* h :
        {static_cast<const HydrodynamicModel*>(&bead),
         static_cast<const HydrodynamicModel*>(&sb)})
    {
        auto C = [&](int N, double lOverD, double d, double E, double eta)
        {
            const double l = lOverD*d;
            return bendingStableDt(*h, N, l, d, E, eta, TimeScheme::euler)
                *E*std::pow(d, 4)/(eta*std::pow(l, 4));
        };
        const double C0 = C(8, 5, 15e-6, 72e9, 100);
        EXPECT_NEAR(C(8, 5, 15e-6, 3e9, 100)/C0, 1, 1e-9);
        EXPECT_NEAR(C(8, 5, 15e-6, 72e9, 0.5)/C0, 1, 1e-9);
        EXPECT_NEAR(C(8, 5, 1e-3, 72e9, 100)/C0, 1, 1e-9);
        std::printf("%s Euler C(N, l/d):\n", h->name());
        for (int N : {2, 4, 8, 16, 32})
        {
            std::printf("  N %2d:", N);
            for (double ld : {2.0, 5.0, 10.0, 20.0})
            {
                std::printf("  l/d %4.0f C %.4f", ld, C(N, ld, 15e-6, 72e9, 100));
            }
            std::printf("\n");
        }
    }
}
