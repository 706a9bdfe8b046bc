/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Passive tracer (hydrodynamics/PassiveTracer.H) against the analytic
    advection in the squeeze flow of dissertation 4.2 (eq. 40): a material
    point moves as x(t) = x0 h0/h, z(t) = z0 h/h0 (y fixed) and a material
    line turns as F p0/|F p0|, F = diag(h0/h, 1, h/h0).
      - the centre of a straight 16-segment fiber and its direction follow
        that map; the scheme (AB2) is second order, so the error falls 4x
        when dt halves (observed order 2 +- 0.2, the ratio at these steps
        is within a few % of 4) and at dt = 1e-3 s of a 0.3 s run it is
        below (r dt)^2 ~ 1e-5 relative (r = |hdot|/h <= 3 1/s);
      - lengths are kept and the fiber stays straight to round-off (1e-12);
      - loads do not act on a tracer: the same step with contact loads
        gives the same state bit for bit.

\*---------------------------------------------------------------------------*/

#include "hydrodynamics/PassiveTracer.H"
#include "flow/AnalyticFlows.H"
#include "integrate/FiberStepper.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace fiberCore;

namespace
{
    const double h0 = 9.6e-3;
    const double hdot = -0.01;

    //- Error of the centre and direction of a straight fiber after T
    void traceError(double dt, double T, double& errX, double& errP,
        double& errLen, double& errStraight)
    {
        SqueezeFlow flow(h0, hdot, 100.0);
        PassiveTracer tracer;
        StepperSettings set;
        set.bending.active = false;
        const Vector3 x0(0.01, 0.004, 0.001);
        const Vector3 p0 = Vector3(0.6, 0.7, 0.1).normalized();
        const double L = 0.025;
        FiberSet fs;
        fs.addStraightFiber(x0 - 0.5*L*p0, p0, L, 16,
            FiberMaterial{0.5e-3, 11.7e6, 0});
        FiberStepper stepper(tracer, set, 16);
        const int n = int(std::lround(T/dt));
        for (int k = 0; k < n; ++k)
        {
            ASSERT_TRUE(stepper.step(fs, flow, k*dt, dt).ok());
        }
        const double h = flow.gap(n*dt);
        const Vector3 xe(x0.x()*h0/h, x0.y(), x0.z()*h/h0);
        const Vector3 pe =
            Vector3(p0.x()*h0/h, p0.y(), p0.z()*h/h0).normalized();
        const Vector3 xc = 0.5*(fs.x[0] + fs.x[16]);
        errX = (xc - xe).norm()/L;
        errP = (fs.p[0] - pe).norm();
        errLen = std::abs((fs.x[16] - fs.x[0]).norm()/L - 1);
        errStraight = 0;
        for (int i = 1; i < 16; ++i)
        {
            errStraight = std::max(errStraight, (fs.p[i] - fs.p[0]).norm());
        }
    }
}


TEST(PassiveTracer, SqueezeFlowAdvection)
{
    const double T = 0.3;
    double eX1, eP1, eL1, eS1, eX2, eP2, eL2, eS2;
    traceError(1e-3, T, eX1, eP1, eL1, eS1);
    traceError(5e-4, T, eX2, eP2, eL2, eS2);
    EXPECT_LT(eX1, 1e-5);
    EXPECT_LT(eP1, 1e-5);
    EXPECT_NEAR(std::log2(eX1/eX2), 2.0, 0.2);
    EXPECT_NEAR(std::log2(eP1/eP2), 2.0, 0.2);
    EXPECT_LT(eL1, 1e-12);
    EXPECT_LT(eS1, 1e-12);
}


TEST(PassiveTracer, LoadsDoNotAct)
{
    SqueezeFlow flow(h0, hdot, 100.0);
    PassiveTracer tracer;
    StepperSettings set;
    FiberSet a, b;
    const Vector3 p0 = Vector3(1, 1, 0).normalized();
    a.addStraightFiber(Vector3(0.002, 0, 0), p0, 0.025, 4,
        FiberMaterial{0.5e-3, 11.7e6, 0});
    b = a;
    SegmentLoads loads;
    loads.reset(4);
    for (int i = 0; i < 4; ++i)
    {
        loads.force[i] = Vector3(1, 2, 3);
        loads.torque[i] = Vector3(0.1, 0, 0.2);
    }
    FiberStepper sa(tracer, set, 4), sb(tracer, set, 4);
    for (int k = 0; k < 10; ++k)
    {
        ASSERT_TRUE(sa.step(a, flow, k*1e-3, 1e-3).ok());
        ASSERT_TRUE(sb.step(b, flow, k*1e-3, 1e-3, &loads).ok());
    }
    for (int i = 0; i < 5; ++i)
    {
        EXPECT_EQ(a.x[i], b.x[i]);
    }
}


TEST(PassiveTracer, HingeVelocitiesFollowTheFlow)
{
    // A bent chain in simple shear: each hinge's velocity relative to the
    // first is the flow's less the stretching part (exact algebra, 1e-12)
    SimpleShearFlow flow(2.0, 1.0);
    PassiveTracer tracer;
    const int N = 3;
    const Vector3 p[N] = {Vector3(1, 0, 0), Vector3(0, 1, 0),
        Vector3(0, 0.6, 0.8)};
    const double l[N] = {1.0, 0.5, 2.0};
    Vector3 x[N + 1];
    x[0] = Vector3(0.3, -0.2, 0.1);
    for (int i = 0; i < N; ++i)
    {
        x[i + 1] = x[i] + l[i]*p[i];
    }
    FlowSample s[2*N];
    for (int i = 0; i < N; ++i)
    {
        flow.sample(&x[i], 1, 0, &s[2*i]);
        flow.sample(&x[i + 1], 1, 0, &s[2*i + 1]);
    }
    Vector3 v[N], w[N];
    PassiveTracer::rates(p, l, N, s, v, w);
    Vector3 V = v[0];
    double Lsum = 0;
    Vector3 mean = Vector3::Zero(), meanFlow = Vector3::Zero();
    for (int i = 0; i < N; ++i)
    {
        EXPECT_LT((v[i] - V).norm(), 1e-12);
        const Vector3 du = s[2*i + 1].u - s[2*i].u;
        const Vector3 Vn = V + l[i]*w[i].cross(p[i]);
        EXPECT_LT(((Vn - V) - (du - du.dot(p[i])*p[i])).norm(), 1e-12);
        mean += l[i]*0.5*(V + Vn);
        meanFlow += l[i]*0.5*(s[2*i].u + s[2*i + 1].u);
        Lsum += l[i];
        V = Vn;
    }
    EXPECT_LT((mean - meanFlow).norm()/Lsum, 1e-12);
}
