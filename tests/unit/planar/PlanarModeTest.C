/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The 2-D planar mode (docs/model.md "2-D planar mode"):
    - the projections are exact for a coordinate-axis normal;
    - two coplanar segments whose axes cross get an in-plane contact
      normal (3-D: +-z) that pushes the one that went through back,
      normal to the other's axis towards its own centre, in either pair
      order; so do axes that cross in projection from different planes,
      and coplanar parallel axes at full overlap; a coplanar pair that
      does not cross gets exactly its 3-D normal;
    - the chain solve with arbitrary 3-D loads returns rates with no
      out-of-plane part (exactly: v_z = 0, w_x = w_y = 0) that solve the
      projected problem: the same rates, bit for bit, as the solve of the
      projected loads, and the hinge constraints hold;
    - a planar chain under arbitrary 3-D loads and a 3-D flow stays planar
      over thousands of steps (p_z = 0 and every hinge at the first hinge's
      z, exactly), for Euler and AB2, implicit and explicit bending, block
      and banded solvers; for a planar problem the planar mode changes
      nothing (bit for bit);
    - a wall of a one-cell-thick mesh (triangles of a vertical quad) pushes
      a mid-plane segment along its in-plane normal.

\*---------------------------------------------------------------------------*/

#include "geometry/PlanarMode.H"
#include "contact/PairContact.H"
#include "contact/WallContact.H"
#include "contact/WallMesh.H"
#include "chain/ChainSystem.H"
#include "integrate/FiberStepper.H"
#include "hydrodynamics/BeadChain.H"
#include "hydrodynamics/SlenderBody.H"
#include "flow/AnalyticFlows.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

using namespace fiberCore;

namespace
{

const Vector3 ez(0, 0, 1);

Segment centred(const Vector3& c, double phi, double l, double a)
{
    const Vector3 p(std::cos(phi), std::sin(phi), 0);
    return Segment{c - 0.5*l*p, p, l, a};
}

ContactParameters params(bool planar)
{
    ContactParameters par = ContactParameters::defaults(1.0, 1.0, 1.0);
    if (planar)
    {
        par.planar = PlanarMode(ez);
    }
    return par;
}

//- A linear flow with a full, arbitrary velocity gradient (out-of-plane
//  velocity and rotation everywhere)
class GeneralLinearFlow
:
    public LinearFlow
{
    Matrix3 L_;
    Vector3 u0_;

public:

    GeneralLinearFlow(const Matrix3& L, const Vector3& u0)
    :
        LinearFlow(1.0),
        L_(L),
        u0_(u0)
    {}

    Matrix3 gradU(double) const override
    {
        return L_;
    }

    Vector3 u0(double) const override
    {
        return u0_;
    }
};

//- The same bits (signed zeros included)
bool sameBits(const Vector3& a, const Vector3& b)
{
    return std::memcmp(a.data(), b.data(), 3*sizeof(double)) == 0;
}

} // End anonymous namespace


TEST(PlanarMode, AxisProjectionsAreExact)
{
    const PlanarMode pm(Vector3(0, 0, 2));
    EXPECT_TRUE(pm.on());
    EXPECT_FALSE(PlanarMode().on());
    const Vector3 u(0.1, -3.7e5, 2.9e-3);
    const Vector3 ip = pm.inPlane(u);
    const Vector3 an = pm.alongNormal(u);
    EXPECT_EQ(ip[0], u[0]);
    EXPECT_EQ(ip[1], u[1]);
    EXPECT_EQ(ip[2], 0.0);
    EXPECT_EQ(an[0], 0.0);
    EXPECT_EQ(an[1], 0.0);
    EXPECT_EQ(an[2], u[2]);

    // keepInPlane, keepAlongNormal: a vector already there keeps its bits
    // (a signed zero included); one that is not is projected
    Vector3 q(-0.0, 2.5, 0.0), r(0.0, -0.0, -1.5);
    const Vector3 q0 = q, r0 = r;
    pm.keepInPlane(q);
    pm.keepAlongNormal(r);
    EXPECT_TRUE(sameBits(q, q0));
    EXPECT_TRUE(sameBits(r, r0));
    Vector3 u1 = u, u2 = u;
    pm.keepInPlane(u1);
    pm.keepAlongNormal(u2);
    EXPECT_EQ(u1, ip);
    EXPECT_EQ(u2, an);

    // A general normal: to round-off
    const PlanarMode g(Vector3(1, 2, 3));
    EXPECT_LT(std::abs(g.inPlane(u).dot(g.n)), 1e-15*u.norm());
    EXPECT_LT((g.alongNormal(u).cross(g.n)).norm(), 1e-15*u.norm());
}


TEST(PlanarContact, CrossingCoplanarAxesGetAnInPlaneNormal)
{
    // An X: the axes cross at an interior point of both (|G| = 0)
    const double a = 0.01;
    const Segment A = centred(Vector3(0.3, 0.2, 0.25), 0.3, 0.2, a);
    // B crosses A 0.04 from A's centre, 0.06 from B's centre
    const Vector3 pB(std::cos(1.9), std::sin(1.9), 0);
    const Vector3 X = A.centre() + 0.04*A.p;
    const Segment B{X - 0.04*pB, pB, 0.2, a};
    const Vector3 zero = Vector3::Zero();

    const PairContact c3 = pairContact(A, B, zero, zero, zero, zero, params(false));
    ASSERT_TRUE(c3.active);
    EXPECT_NEAR(std::abs(c3.n.dot(ez)), 1.0, 1e-12);    // the 3-D choice: +-z

    const PairContact c2 = pairContact(A, B, zero, zero, zero, zero, params(true));
    ASSERT_TRUE(c2.active);
    EXPECT_EQ(c2.n[2], 0.0);
    EXPECT_NEAR(c2.n.norm(), 1.0, 1e-15);
    EXPECT_LT(std::abs(c2.n.dot(A.p)), 1e-15);              // normal to A's axis
    EXPECT_GT(c2.n.dot(B.centre() - A.centre()), 0.0);      // towards B's centre
    EXPECT_EQ(c2.force[2], 0.0);
    EXPECT_EQ(c2.point[2], A.x0[2]);
    EXPECT_EQ(c2.fN, c3.fN);                                // same law, |G| = 0

    // The pair the other way round: the same push on each segment
    const PairContact cs = pairContact(B, A, zero, zero, zero, zero, params(true));
    ASSERT_TRUE(cs.active);
    EXPECT_EQ(cs.n, Vector3(-c2.n));
}


TEST(PlanarContact, SegmentThatWentThroughIsPushedBack)
{
    // A T whose stem B went 0.3 a through the bar A (crossing 0.3 a from
    // B's end, in A's interior): B is pushed back across A's axis, towards
    // its own centre, whichever of the two is first in the pair; likewise
    // for a corner overlap (both crossing points near an end: the nearer
    // one, relative to its length, went through)
    const double a = 0.01;
    const Vector3 zero = Vector3::Zero();
    const Segment bar = centred(Vector3(0, 0, 0.25), 0.0, 0.2, a);
    const double th = 1.2;
    const Vector3 pS(std::cos(th), std::sin(th), 0);
    const Segment stem{Vector3(0.02, 0, 0.25) - 0.3*a*pS, pS, 0.05, a};
    const Vector3 back(0, 1, 0);        // stem's centre is at y > 0
    const PairContact ab = pairContact(bar, stem, zero, zero, zero, zero, params(true));
    const PairContact ba = pairContact(stem, bar, zero, zero, zero, zero, params(true));
    ASSERT_TRUE(ab.active);
    ASSERT_TRUE(ba.active);
    EXPECT_EQ(ab.n, back);              // +F n on the stem (B)
    EXPECT_EQ(ba.n, Vector3(-back));    // -F n on the stem (A)

    // Corner overlap: C's end 0.2 a through D near D's end
    const Segment D = centred(Vector3(0, 0, 0.25), 0.0, 0.05, a);
    const Segment C{Vector3(0.02, 0, 0.25) - 0.2*a*pS, pS, 0.05, a};
    const PairContact dc = pairContact(D, C, zero, zero, zero, zero, params(true));
    const PairContact cd = pairContact(C, D, zero, zero, zero, zero, params(true));
    EXPECT_EQ(dc.n, back);
    EXPECT_EQ(cd.n, Vector3(-back));
}


TEST(PlanarContact, CoincidentCentresAndParallelOverlap)
{
    const double a = 0.01;
    const Vector3 zero = Vector3::Zero();
    const Vector3 c(-0.2, -0.05, 0.25);

    // X at both centres: B's centre is on A's axis; towards B's direction
    const Segment A = centred(c, 0.3, 0.2, a);
    const Segment B = centred(c, 1.6, 0.2, a);
    const PairContact x = pairContact(A, B, zero, zero, zero, zero, params(true));
    ASSERT_TRUE(x.active);
    EXPECT_EQ(x.n[2], 0.0);
    EXPECT_LT(std::abs(x.n.dot(A.p)), 1e-15);
    EXPECT_GT(x.n.dot(B.p), 0.0);

    // Coplanar, parallel, overlapping axes (3-D: anyNormal(pA))
    const Segment P = centred(c + 0.05*A.p, 0.3, 0.2, a);
    const PairContact q = pairContact(A, P, zero, zero, zero, zero, params(true));
    ASSERT_TRUE(q.active);
    EXPECT_EQ(q.n[2], 0.0);
    EXPECT_LT(std::abs(q.n.dot(A.p)), 1e-15);
    EXPECT_NEAR(q.n.norm(), 1.0, 1e-15);
}


TEST(PlanarContact, AxesCrossingInProjectionFromAnotherPlane)
{
    // B half a radius above A's plane, crossing it in projection: G = +-dz
    // e_z exactly along the normal
    const double a = 0.01;
    const Vector3 zero = Vector3::Zero();
    const Segment A = centred(Vector3(0, 0, 0.25), 0.0, 0.2, a);
    // B crosses A 0.014 from its end (B's centre at +y)
    const Segment B = centred(Vector3(0.03, 0.08, 0.25 + 0.5*a), 1.2, 0.2, a);
    const PairContact c3 = pairContact(A, B, zero, zero, zero, zero, params(false));
    const PairContact c2 = pairContact(A, B, zero, zero, zero, zero, params(true));
    ASSERT_TRUE(c3.active);
    ASSERT_TRUE(c2.active);
    EXPECT_NEAR(c3.n[2], 1.0, 1e-12);
    EXPECT_EQ(c2.n[2], 0.0);
    EXPECT_EQ(c2.n, Vector3(0, 1, 0));      // B pushed back, to its centre's side
    EXPECT_EQ(c2.fN, c3.fN);    // the gap is the 3-D distance

    // Round-off out of the plane only (1e-17 m): still in-plane
    const Segment R = centred(Vector3(0.03, 0.08, 0.25 + 1e-17), 1.2, 0.2, a);
    const PairContact r = pairContact(A, R, zero, zero, zero, zero, params(true));
    ASSERT_TRUE(r.active);
    EXPECT_EQ(r.n[2], 0.0);
    EXPECT_GT(r.n[1], 0.99);
}


TEST(PlanarContact, NonCrossingCoplanarPairUnchanged)
{
    // Touching side by side and a T: G lies in the plane, the normal is
    // G/|G| in both modes, bit for bit; friction included
    const double a = 0.01;
    ContactParameters p3 = params(false);
    ContactParameters p2 = params(true);
    p3.mu = p2.mu = 0.3;
    const Vector3 vA(0.1, -0.2, 0), wA(0, 0, 0.7), vB(-0.05, 0.3, 0), wB(0, 0, -1.1);
    const Segment A = centred(Vector3(0.1, 0.2, 0.25), 0.4, 0.2, a);
    const Vector3 m(-std::sin(0.4), std::cos(0.4), 0);
    for (const Segment& B :
    {
        centred(A.centre() + 2.05*a*m, 0.5, 0.2, a),
        centred(A.centre() + (2.05*a + 0.1)*m, 0.4 + 0.5*M_PI, 0.2, a)
    })
    {
        const PairContact c3 = pairContact(A, B, vA, wA, vB, wB, p3);
        const PairContact c2 = pairContact(A, B, vA, wA, vB, wB, p2);
        ASSERT_TRUE(c3.active);
        EXPECT_EQ(c2.n, c3.n);
        EXPECT_EQ(c2.force, c3.force);
        EXPECT_EQ(c2.point, c3.point);
        EXPECT_EQ(c2.force[2], 0.0);
    }
}


TEST(PlanarChain, SolveOfArbitraryLoadsIsThePlanarSolve)
{
    // A bent planar chain (directions in z = const) with random 3-D flow
    // and load terms: the planar solve equals, bit for bit, the solve of
    // the projected loads, has no out-of-plane rate at all, and its rates
    // satisfy the hinge constraints
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-1, 1);
    BeadChain hydro;
    const int N = 6;
    const double d = 0.02, a = 0.5*d;
    const std::vector<double> phi{0.1, 0.5, 0.2, -0.4, -0.1, 0.6};
    const PlanarMode pm(ez);
    for (const ChainSolver solver : {ChainSolver::block, ChainSolver::banded})
    {
        for (const bool implicit : {false, true})
        {
            ChainSystem sysP(N, solver), sysR(N, solver), sys3(N, solver);
            sysP.planar = pm;
            SampleLayout lay;
            std::vector<double> ls(N, 0.05);
            hydro.layout(ls.data(), N, d, lay);
            for (int i = 0; i < N; ++i)
            {
                const Vector3 p(std::cos(phi[i]), std::sin(phi[i]), 0);
                std::vector<FlowSample> samp(lay.begin[i + 1] - lay.begin[i]);
                for (FlowSample& q : samp)
                {
                    q.eta = 1;
                    q.u = Vector3(U(rng), U(rng), U(rng));
                    q.Omega = Vector3(U(rng), U(rng), U(rng));
                }
                SegmentResistance R;
                hydro.resistance(p, ls[i], 0.3, d, &lay.s[lay.begin[i]],
                    &lay.weight[lay.begin[i]], int(samp.size()), samp.data(), R);
                const Vector3 Fc(U(rng), U(rng), U(rng));
                const Vector3 Tc(0.1*U(rng), 0.1*U(rng), 0.1*U(rng));
                const Vector3 M(0.01*U(rng), 0.01*U(rng), 0.01*U(rng));
                for (ChainSystem* s : {&sysP, &sys3})
                {
                    s->p[i] = p; s->l[i] = ls[i]; s->R[i] = R;
                    s->Fc[i] = Fc; s->Tc[i] = Tc;
                    s->M[i] = i > 0 ? M : Vector3::Zero();
                    s->c[i] = implicit && i > 0 ? 0.02 : 0;
                }
                // The reference: the loads projected by hand
                SegmentResistance Rp = R;
                Rp.fF = pm.inPlane(R.fF);
                Rp.fT = pm.alongNormal(R.fT);
                sysR.p[i] = p; sysR.l[i] = ls[i]; sysR.R[i] = Rp;
                sysR.Fc[i] = pm.inPlane(Fc); sysR.Tc[i] = pm.alongNormal(Tc);
                sysR.M[i] = i > 0 ? pm.alongNormal(M) : Vector3::Zero();
                sysR.c[i] = sysP.c[i];
            }
            const SolveStatus stP = sysP.solve(N, 1.0, a);
            const SolveStatus stR = sysR.solve(N, 1.0, a);
            const SolveStatus st3 = sys3.solve(N, 1.0, a);
            ASSERT_TRUE(stP.ok()) << stP.message();
            ASSERT_TRUE(stR.ok());
            ASSERT_TRUE(st3.ok());
            double out3 = 0;
            for (int i = 0; i < N; ++i)
            {
                EXPECT_EQ(sysP.v[i], sysR.v[i]);
                EXPECT_EQ(sysP.w[i], sysR.w[i]);
                EXPECT_EQ(sysP.v[i][2], 0.0);
                EXPECT_EQ(sysP.w[i][0], 0.0);
                EXPECT_EQ(sysP.w[i][1], 0.0);
                EXPECT_EQ(sysP.X[i][2], 0.0);
                out3 = std::max({out3, std::abs(sys3.v[i][2]),
                    std::abs(sys3.w[i][0]), std::abs(sys3.w[i][1])});
                if (i + 1 < N)
                {
                    const Vector3 gap = sysP.v[i]
                        + sysP.w[i].cross(ls[i]*sysP.p[i]) - sysP.v[i + 1];
                    EXPECT_LT(gap.norm(), 1e-12*stP.Uref);
                }
            }
            EXPECT_GT(out3, 1e-3);      // the 3-D solve does leave the plane
            EXPECT_LE(stP.constraintResidual, 1e-12);
        }
    }
}


TEST(PlanarChain, StaysPlanarUnderArbitraryLoadsForManySteps)
{
    // A bent 5-segment fiber in the plane z = 0.25, a linear flow with an
    // arbitrary gradient (u_z, Omega_x, Omega_y everywhere) and random 3-D
    // loads each step: 3000 steps, every scheme, bending form and solver
    Matrix3 L;
    L << 0.3, 1.0, 0.4,
        -0.2, -0.1, 0.7,
         0.5, -0.6, -0.2;
    const GeneralLinearFlow flow(L, Vector3(0.05, -0.02, 0.3));
    SlenderBody hydro;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-1, 1);
    for (const TimeScheme scheme : {TimeScheme::euler, TimeScheme::adamsBashforth2})
    {
        for (const bool implicit : {false, true})
        {
            for (const ChainSolver solver : {ChainSolver::block, ChainSolver::banded})
            {
                StepperSettings set;
                set.scheme = scheme;
                set.bending.implicit = implicit;
                set.solver = solver;
                set.planar = PlanarMode(ez);
                FiberSet fs;
                std::vector<Vector3> dirs;
                for (const double phi : {0.0, 0.3, 0.5, 0.2, -0.2})
                {
                    dirs.emplace_back(std::cos(phi), std::sin(phi), 0);
                }
                fs.addFiber(Vector3(-0.1, 0.05, 0.25), dirs,
                    std::vector<double>(5, 0.04), FiberMaterial{0.01, 2e4, 0});
                FiberStepper stepper(hydro, set, 5);
                SegmentLoads loads;
                double turned = 0;
                const Vector3 p0 = fs.p[0];
                for (int n = 0; n < 3000; ++n)
                {
                    loads.reset(5);
                    for (int k = 0; k < 5; ++k)
                    {
                        loads.add(k, 0.04*Vector3(U(rng), U(rng), U(rng)),
                            1e-4*Vector3(U(rng), U(rng), U(rng)));
                    }
                    const SolveStatus st =
                        stepper.step(fs, flow, n*1e-3, 1e-3, &loads);
                    ASSERT_TRUE(st.ok()) << st.message() << " at step " << n;
                    turned = std::max(turned, (fs.p[0] - p0).norm());
                }
                for (int k = 0; k < 5; ++k)
                {
                    EXPECT_EQ(fs.p[k][2], 0.0);
                    EXPECT_NEAR(fs.p[k].norm(), 1.0, 1e-13);
                    EXPECT_EQ(fs.v[k][2], 0.0);
                    EXPECT_EQ(fs.w[k][0], 0.0);
                    EXPECT_EQ(fs.w[k][1], 0.0);
                    EXPECT_EQ(fs.vHist[k][2], 0.0);
                }
                for (int h = 0; h <= 5; ++h)
                {
                    EXPECT_EQ(fs.x[h][2], 0.25);
                }
                EXPECT_GT(turned, 0.1);     // it did move in the plane
            }
        }
    }
}


TEST(PlanarChain, PlanarProblemIsUnchangedBitForBit)
{
    // Coplanar fiber, planar flow (simple shear in x-y), in-plane loads:
    // the planar mode must not change a single bit
    SimpleShearFlow flow(1.0, 1.0);
    BeadChain hydro;
    for (const TimeScheme scheme : {TimeScheme::euler, TimeScheme::adamsBashforth2})
    {
        FiberSet A, B;
        std::vector<Vector3> dirs;
        for (const double phi : {0.2, 0.6, 0.3, -0.3})
        {
            dirs.emplace_back(std::cos(phi), std::sin(phi), 0);
        }
        for (FiberSet* fs : {&A, &B})
        {
            fs->addFiber(Vector3(0.1, -0.05, 0.5), dirs,
                std::vector<double>(4, 0.05), FiberMaterial{0.01, 3e3, 0});
        }
        StepperSettings s3;
        s3.scheme = scheme;
        StepperSettings s2 = s3;
        s2.planar = PlanarMode(ez);
        FiberStepper st3(hydro, s3, 4), st2(hydro, s2, 4);
        SegmentLoads loads;
        loads.reset(4);
        loads.add(1, Vector3(0.02, 0.01, 0), Vector3(1e-3, -2e-3, 0));
        for (int n = 0; n < 500; ++n)
        {
            ASSERT_TRUE(st3.step(A, flow, n*0.01, 0.01, &loads).ok());
            ASSERT_TRUE(st2.step(B, flow, n*0.01, 0.01, &loads).ok());
        }
        for (std::size_t k = 0; k < A.p.size(); ++k)
        {
            EXPECT_TRUE(sameBits(A.p[k], B.p[k]));
            EXPECT_TRUE(sameBits(A.v[k], B.v[k]));
            EXPECT_TRUE(sameBits(A.w[k], B.w[k]));
            EXPECT_TRUE(sameBits(A.vHist[k], B.vHist[k]));
            EXPECT_TRUE(sameBits(A.wHist[k], B.wHist[k]));
        }
        for (std::size_t h = 0; h < A.x.size(); ++h)
        {
            EXPECT_TRUE(sameBits(A.x[h], B.x[h]));
        }
    }
}


TEST(PlanarWall, WallOfAOneCellThickMeshPushesInThePlane)
{
    // The wall y = 0 of a mesh z in [0.2, 0.3]: one quad in two triangles
    // (normal +y into the fluid); a mid-plane segment 1.5 a above it,
    // parallel, and one tilted towards it (its end nearer)
    const std::vector<Vector3> pts{{-1, 0, 0.2}, {1, 0, 0.2}, {1, 0, 0.3}, {-1, 0, 0.3}};
    const std::vector<std::array<int, 3>> tris{{0, 2, 1}, {0, 3, 2}};
    WallMesh wall(pts, tris, 0.5);
    const double a = 0.01;
    ContactParameters par = params(true);
    par.mu = 0.3;
    const Vector3 v(0.2, -0.1, 0), w(0, 0, 0.5);
    std::vector<WallMesh::Contact> out;
    for (const Segment& S :
    {
        Segment{Vector3(-0.1, 1.5*a, 0.25), Vector3(1, 0, 0), 0.2, a},
        centred(Vector3(0.3, 0.1*std::sin(0.2) + 1.4*a, 0.25), -0.2, 0.2, a)
    })
    {
        ASSERT_EQ(wall.segmentContacts(S, v, w, par, out), 1);
        EXPECT_EQ(out[0].pc.n, Vector3(0, 1, 0));
        EXPECT_EQ(out[0].pc.force[2], 0.0);
        EXPECT_EQ(out[0].pc.point[2], 0.25);
    }
}
