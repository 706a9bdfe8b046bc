/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Analytic flows (MODEL.md "Hydrodynamics"): u, Omega = curl(u)/2 and
    gradU of each flow, the squeeze flow of the dissertation (section 4.2,
    eqs. 39/40), and the Carreau viscosity from gdot = sqrt(2 D:D). All
    comparisons are exact formulas: tolerance a few ulps (1e-14).

\*---------------------------------------------------------------------------*/

#include "flow/AnalyticFlows.H"
#include <gtest/gtest.h>

using namespace fiberCore;

namespace
{
    FlowSample at(const FlowField& f, const Vector3& x, double t = 0)
    {
        FlowSample s;
        f.sample(&x, 1, t, &s);
        return s;
    }

    //- gradU by central differences of u (exact for linear u)
    Matrix3 fdGrad(const FlowField& f, const Vector3& x, double t)
    {
        Matrix3 G;
        for (int j = 0; j < 3; ++j)
        {
            Vector3 e = Vector3::Zero();
            e[j] = 0.5;
            G.col(j) = (at(f, x + e, t).u - at(f, x - e, t).u);
        }
        return G;
    }
}


TEST(AnalyticFlows, ShearRotationExtensionUniform)
{
    const Vector3 x(0.3, -0.7, 1.1);
    SimpleShearFlow shear(2.0, 3.0);
    FlowSample s = at(shear, x);
    EXPECT_LT((s.u - Vector3(2*x.y(), 0, 0)).norm(), 1e-14);
    EXPECT_LT((s.Omega - Vector3(0, 0, -1.0)).norm(), 1e-14);   // curl/2
    EXPECT_TRUE(s.hasGradU);
    EXPECT_EQ(s.gradU(0, 1), 2.0);
    EXPECT_EQ(s.eta, 3.0);
    EXPECT_NEAR(shearRate(s.gradU), 2.0, 1e-14);

    const Vector3 Om(0.1, 0.2, -0.3), x0(1, 2, 3);
    RigidRotationFlow rot(Om, 1.0, x0);
    s = at(rot, x);
    EXPECT_LT((s.u - Om.cross(x - x0)).norm(), 1e-14);
    EXPECT_LT((s.Omega - Om).norm(), 1e-14);
    EXPECT_NEAR(shearRate(s.gradU), 0.0, 1e-14);

    PlanarExtensionFlow ext(0.5, 1.0);
    s = at(ext, x);
    EXPECT_LT((s.u - Vector3(0.5*x.x(), -0.5*x.y(), 0)).norm(), 1e-14);
    EXPECT_NEAR(s.gradU.trace(), 0.0, 1e-15);
    EXPECT_LT(s.Omega.norm(), 1e-15);
    EXPECT_NEAR(shearRate(s.gradU), 2*0.5, 1e-14);              // sqrt(2*2 e^2)

    UniformFlow uni(Vector3(1, 2, 3), 1.0);
    s = at(uni, x);
    EXPECT_EQ(s.u, Vector3(1, 2, 3));
    EXPECT_EQ(s.gradU, Matrix3::Zero());

    for (const LinearFlow* f :
        {static_cast<const LinearFlow*>(&shear),
         static_cast<const LinearFlow*>(&rot),
         static_cast<const LinearFlow*>(&ext)})
    {
        EXPECT_LT((fdGrad(*f, x, 0) - f->gradU(0)).norm(), 1e-14);
    }
}


TEST(AnalyticFlows, SqueezeFlowFollowsClosingWalls)
{
    // Gap h(t) = h0 + hdot t; the walls z = +-h/2 move at +-hdot/2 and the
    // flow moves with them (eq. 40); it is solenoidal; eq. 39 is not
    const double h0 = 4e-3, hdot = -1e-3;
    SqueezeFlow sq(h0, hdot, 10.0);
    const double t = 1.5;
    const double h = h0 + hdot*t;
    EXPECT_DOUBLE_EQ(sq.gap(t), h);
    FlowSample top = at(sq, Vector3(0.02, 0.01, 0.5*h), t);
    EXPECT_NEAR(top.u.z(), 0.5*hdot, 1e-16);
    EXPECT_NEAR(top.u.y(), 0.0, 1e-16);
    EXPECT_NEAR(top.u.x(), -hdot/h*0.02, 1e-15);          // fills the mould in x
    EXPECT_NEAR(top.gradU.trace(), 0.0, 1e-15);
    EXPECT_LT((fdGrad(sq, Vector3(0.01, 0, 0), t) - top.gradU).norm(), 1e-14);

    SqueezeFlow pre(h0, hdot, 10.0, true);
    FlowSample s = at(pre, Vector3(0.02, 0.01, 0.5*h), t);
    EXPECT_EQ(s.u.x(), 0.0);
    EXPECT_NEAR(s.u.z(), 0.5*hdot, 1e-16);
    EXPECT_NEAR(s.gradU.trace(), hdot/h, 1e-15);
    EXPECT_THROW(sq.gradU(h0/-hdot + 1), std::domain_error);
}


TEST(AnalyticFlows, CarreauViscosity)
{
    const CarreauViscosity law{1e4, 10.0, 0.5, 0.4};
    EXPECT_DOUBLE_EQ(law.viscosity(0), 1e4);
    // gdot = 2: [1 + (0.5*2)^2]^((0.4-1)/2) = 2^-0.3
    EXPECT_NEAR(law.viscosity(2.0), 10 + (1e4 - 10)*std::pow(2.0, -0.3), 1e-10);
    // Power-law limit: eta - etaInf -> (eta0 - etaInf)(k gdot)^(n-1), the
    // relative correction ~ (n-1)/2 (k gdot)^-2 = 1e-12 at k gdot = 5e5
    EXPECT_NEAR((law.viscosity(1e6) - 10)/((1e4 - 10)*std::pow(0.5e6, -0.6)),
        1, 1e-9);
    SimpleShearFlow shear(2.0, 1.0);
    shear.setCarreau(law);
    EXPECT_NEAR(at(shear, Vector3(1, 1, 1)).eta, law.viscosity(2.0), 1e-10);
    // Rigid rotation has no shear: eta0
    RigidRotationFlow rot(Vector3(0, 0, 5), 1.0);
    rot.setCarreau(law);
    EXPECT_DOUBLE_EQ(at(rot, Vector3(1, 1, 1)).eta, 1e4);
}
