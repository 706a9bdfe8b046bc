/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Unit tests of the excluded-volume force, Coulomb friction, the loads on
    both segments and wall contact (MODEL.md "Contacts").

\*---------------------------------------------------------------------------*/

#include "contact/PairContact.H"
#include "contact/WallContact.H"
#include "geometry/ClosestPoints.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fiberCore;

namespace
{

// Fiber radius 1e-5 m, segment length 1e-4 m, eta = 10 Pa s, gdotRef = 10/s
constexpr double a = 1e-5;
constexpr double l = 1e-4;

ContactParameters parameters(double mu)
{
    ContactParameters par = ContactParameters::defaults(10.0, 10.0, l);
    par.mu = mu;
    return par;
}

Segment segment(const Vector3& x0, const Vector3& dir, double len = l)
{
    return Segment{x0, dir.normalized(), len, a};
}

const Vector3 zero = Vector3::Zero();

} // End anonymous namespace


TEST(excludedVolume, defaults)
{
    // A_ev = eta gdotRef l^2 = 10*10*1e-8; B_ev = 10; hCut = ln(1e3)/10;
    // epsV = 0.1 gdotRef l
    const ExcludedVolume ev = ExcludedVolume::defaults(10.0, 10.0, l);
    EXPECT_DOUBLE_EQ(ev.Aev, 1e-6);
    EXPECT_DOUBLE_EQ(ev.Bev, 10.0);
    EXPECT_DOUBLE_EQ(ev.hCut, std::log(1e3)/10.0);
    EXPECT_DOUBLE_EQ(ev.cutoffDistance(a, a, a), (2.0 + ev.hCut)*a);
    const ContactParameters par = ContactParameters::defaults(10.0, 10.0, l);
    EXPECT_DOUBLE_EQ(par.epsV, 0.1*10.0*l);
    EXPECT_EQ(par.mu, 0.0);
}

TEST(excludedVolume, continuousAtCutoff)
{
    const ExcludedVolume ev = ExcludedVolume::defaults(10.0, 10.0, l);
    const double hc = ev.hCut;
    EXPECT_EQ(ev.force(hc), 0.0);
    EXPECT_EQ(ev.force(hc + 1e-9), 0.0);
    EXPECT_EQ(ev.force(10.0), 0.0);
    // Inside: F(hc - x) = A e^{-B hc} (e^{B x} - 1) = A e^{-B hc} (B x + r),
    // 0 <= r <= (B x)^2 for B x <= 1: so F -> 0 linearly (no jump)
    const double slope = ev.Aev*ev.Bev*std::exp(-ev.Bev*hc);
    for (double x : {1e-2, 1e-4, 1e-8})
    {
        const double F = ev.force(hc - x);
        EXPECT_GT(F, 0.0);
        EXPECT_GE(F, slope*x*(1.0 - 1e-12));
        EXPECT_LE(F, slope*x + ev.Aev*std::exp(-ev.Bev*hc)*std::pow(ev.Bev*x, 2));
    }
    // Monotone decreasing in h
    double last = HUGE_VAL;
    for (double h = -2.0; h < hc; h += 0.01)
    {
        const double F = ev.force(h);
        EXPECT_LT(F, last);
        last = F;
    }
}

TEST(excludedVolume, finiteAtFullOverlap)
{
    const ContactParameters par = parameters(0.0);
    const double Fmax = par.ev.Aev*(std::exp(2.0*par.ev.Bev) - std::exp(-par.ev.Bev*par.ev.hCut));
    // Crossing axes through one point, then identical segments
    const Segment A = segment(Vector3(0, 0, 0), Vector3(1, 0, 0));
    const Segment B = segment(Vector3(0.5*l, -0.5*l, 0), Vector3(0, 1, 0));
    for (const Segment& S : {B, A})
    {
        const PairContact pc = pairContact(A, S, zero, zero, zero, zero, par);
        ASSERT_TRUE(pc.active);
        EXPECT_TRUE(pc.force.allFinite() && pc.point.allFinite());
        EXPECT_NEAR(pc.n.norm(), 1.0, 1e-15);
        EXPECT_NEAR(pc.fN, Fmax, 1e-12*Fmax);
    }
}

TEST(excludedVolume, overlapUnderLoad)
{
    // Crossed fibers, B pushed onto A by a constant load F along -z, with
    // overdamped motion z' = (F_ev - F)/zeta integrated by explicit Euler
    // from the cut-off to its fixed point F_ev(h*) = F. With
    // dt = zeta a/(B_ev F): away from the fixed point (h > h*) a step moves
    // at most dt F/zeta = a/B_ev, so ~B_ev (hCut + 2) < 30 steps reach it;
    // there the contact stiffness is k* = (B_ev/a)(F + A_ev e^{-B_ev hCut})
    // and the error is multiplied by |1 - dt k*/zeta| = e^{-B_ev hCut}
    // A_ev/F <= 1e-2 per step. 400 steps leave round-off, so delta matches
    // the formula to 1e-9 a (far above the ~1e-15 a round-off of z).
    const ContactParameters par = parameters(0.0);
    const Segment A = segment(Vector3(-0.5*l, 0, 0), Vector3(1, 0, 0));
    for (double load : {0.1, 1.0, 10.0, 100.0})
    {
        const double F = load*par.ev.Aev;
        const double zeta = 1.0;
        const double dt = zeta*a/(par.ev.Bev*F);
        double z = (2.0 + par.ev.hCut)*a;
        for (int step = 0; step < 400; ++step)
        {
            const Segment B = segment(Vector3(0, -0.5*l, z), Vector3(0, 1, 0));
            const PairContact pc = pairContact(A, B, zero, zero, zero, zero, par);
            z += dt*(pc.force.z() - F)/zeta;
        }
        const double delta = 2.0*a - z;
        const double bound = par.ev.overlapUnderLoad(F, a);
        EXPECT_NEAR(delta, bound, 1e-9*a) << "load " << load;
        // MODEL.md's unshifted form (a/B) ln(F/A) is the bound up to the
        // shift: delta - (a/B) ln(F/A) = (a/B) ln(1 + e^{-B hc} A/F) <= 1e-3 a/(B load)
        EXPECT_LE(delta - (a/par.ev.Bev)*std::log(load), 1e-3*a/(par.ev.Bev*load) + 1e-9*a);
    }
    // With the defaults, a load of 100 A_ev overlaps by (a/10) ln(100) = 0.46 a
    EXPECT_LT(par.ev.overlapUnderLoad(100.0*par.ev.Aev, a), 0.47*a);
}

TEST(excludedVolume, newtonThirdLawAndMoments)
{
    // Random close pairs with random velocities and friction: the loads of
    // A and B sum to zero force and zero moment about the origin. Round-off:
    // each moment is |x| |F| (1e-4 m times F) computed to ~1e-15 relative.
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    const ContactParameters par = parameters(0.4);
    int nActive = 0;
    for (int k = 0; k < 500; ++k)
    {
        std::vector<Segment> seg
        {
            segment(l*Vector3(U(gen), U(gen), U(gen)), Vector3(U(gen), U(gen), U(gen))),
            segment(Vector3::Zero(), Vector3(U(gen), U(gen), U(gen)))
        };
        // Put B's point at sB = l/2 within 2.5 a of a random point of A
        const Vector3 target = seg[0].at(l*0.5*(1.0 + U(gen))) + 2.5*a*Vector3(U(gen), U(gen), U(gen));
        seg[1].x0 = target - 0.5*l*seg[1].p;
        const double vs = 1e-3;
        std::vector<Vector3> v{vs*Vector3(U(gen), U(gen), U(gen)), vs*Vector3(U(gen), U(gen), U(gen))};
        std::vector<Vector3> w{(vs/l)*Vector3(U(gen), U(gen), U(gen)), (vs/l)*Vector3(U(gen), U(gen), U(gen))};
        SegmentLoads loads;
        loads.reset(2);
        const std::vector<NeighbourPair> pairs{{0, 1, Vector3::Zero()}};
        nActive += addContactLoads(seg, v, w, pairs, par, loads);

        const Vector3 fSum = loads.force[0] + loads.force[1];
        const Vector3 mSum =
            loads.torque[0] + seg[0].x0.cross(loads.force[0])
          + loads.torque[1] + seg[1].x0.cross(loads.force[1]);
        const double F = loads.force[0].norm();
        EXPECT_LE(fSum.norm(), 1e-15*F);
        EXPECT_LE(mSum.norm(), 1e-14*F*l*3.0);
    }
    EXPECT_GT(nActive, 100);
}

TEST(excludedVolume, momentAboutStartHinge)
{
    // Without friction the moment on A about its hinge equals the normal
    // force acting at the axis point xA(sA): same line of action
    const ContactParameters par = parameters(0.0);
    const Segment A = segment(Vector3(0, 0, 0), Vector3(1, 0, 0));
    const Segment B = segment(Vector3(0.7*l, 0.1*l, 1.5*a), Vector3(0, -1, 0.2));
    std::vector<Segment> seg{A, B};
    SegmentLoads loads;
    loads.reset(2);
    ASSERT_EQ(addContactLoads(seg, {}, {}, {{0, 1, zero}}, par, loads), 1);
    const ClosestPoints cp = closestPoints(A, B);
    const Vector3 n = cp.G.normalized();
    const double fN = par.ev.force(cp.G.norm()/a - 2.0);
    EXPECT_NEAR((loads.force[0] + fN*n).norm(), 0.0, 1e-14*fN);
    EXPECT_NEAR((loads.force[1] - fN*n).norm(), 0.0, 1e-14*fN);
    const Vector3 mA = (A.at(cp.sA) - A.x0).cross(-fN*n);
    const Vector3 mB = (B.at(cp.sB) - B.x0).cross(fN*n);
    EXPECT_NEAR((loads.torque[0] - mA).norm(), 0.0, 1e-13*fN*l);
    EXPECT_NEAR((loads.torque[1] - mB).norm(), 0.0, 1e-13*fN*l);
}

TEST(excludedVolume, periodicShiftUsesImage)
{
    // The pair (0, 1) with shift s gives the same loads as B placed at its
    // image; the image's moment arm is from the shifted hinge
    const ContactParameters par = parameters(0.3);
    const Vector3 shift(-1e-3, 0, 0);
    const Segment A = segment(Vector3(0, 0, 0), Vector3(1, 0.1, 0));
    Segment Bimage = segment(Vector3(0.3*l, -0.5*l, 1.8*a), Vector3(0, 1, 0));
    Segment B = Bimage;
    B.x0 -= shift;
    const std::vector<Vector3> v{Vector3(1e-3, 0, 0), zero};
    const std::vector<Vector3> w{zero, Vector3(0, 0, 5.0)};
    SegmentLoads l1, l2;
    l1.reset(2);
    l2.reset(2);
    ASSERT_EQ(addContactLoads({A, B}, v, w, {{0, 1, shift}}, par, l1), 1);
    ASSERT_EQ(addContactLoads({A, Bimage}, v, w, {{0, 1, zero}}, par, l2), 1);
    for (int k = 0; k < 2; ++k)
    {
        const double F = l2.force[k].norm();
        EXPECT_NEAR((l1.force[k] - l2.force[k]).norm(), 0.0, 1e-14*F);
        EXPECT_NEAR((l1.torque[k] - l2.torque[k]).norm(), 0.0, 1e-12*F*l);
    }
}

TEST(friction, opposesSliding)
{
    // Friction on A = force on A minus its normal part; it must point
    // against the tangential relative velocity at the contact, never exceed
    // mu F_ev, and be parallel to dv_t
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    const ContactParameters par = parameters(0.5);
    const Segment A = segment(Vector3(0, 0, 0), Vector3(1, 0, 0));
    const Segment B = segment(Vector3(0.5*l, -0.5*l, 1.9*a), Vector3(0, 1, 0));
    for (int k = 0; k < 200; ++k)
    {
        const Vector3 vA = 1e-3*Vector3(U(gen), U(gen), U(gen));
        const Vector3 wA = 10.0*Vector3(U(gen), U(gen), U(gen));
        const Vector3 vB = 1e-3*Vector3(U(gen), U(gen), U(gen));
        const Vector3 wB = 10.0*Vector3(U(gen), U(gen), U(gen));
        const PairContact pc = pairContact(A, B, vA, wA, vB, wB, par);
        ASSERT_TRUE(pc.active);
        const Vector3 fA = -pc.force;
        const Vector3 fric = fA + pc.fN*pc.n;
        // Independent contact-point velocity: the contact is on the z axis
        // above A's point x = l/2, at z = 0.95 a (the middle of the gap)
        const Vector3 xc(0.5*l, 0, 0.95*a);
        EXPECT_NEAR((pc.point - xc).norm(), 0.0, 1e-15);
        const Vector3 dv = (vA + wA.cross(xc - A.x0)) - (vB + wB.cross(xc - B.x0));
        const Vector3 dvt(dv.x(), dv.y(), 0.0);
        EXPECT_LT(fric.dot(dvt), 0.0);
        EXPECT_LE(fric.norm(), par.mu*pc.fN*(1.0 + 1e-14));
        EXPECT_NEAR(fric.cross(dvt).norm(), 0.0, 1e-12*fric.norm()*dvt.norm());
        EXPECT_NEAR(fric.z(), 0.0, 1e-15*pc.fN);
    }
}

TEST(friction, vanishesSmoothlyAtZeroSliding)
{
    const ContactParameters par = parameters(0.5);
    const Segment A = segment(Vector3(0, 0, 0), Vector3(1, 0, 0));
    const Segment B = segment(Vector3(0.5*l, -0.5*l, 1.9*a), Vector3(0, 1, 0));
    const double fN = pairContact(A, B, zero, zero, zero, zero, par).fN;
    auto friction = [&](const Vector3& vA)
    {
        const PairContact pc = pairContact(A, B, vA, zero, zero, zero, par);
        return Vector3(-pc.force - (-pc.fN*pc.n));
    };
    // Exactly zero at dv_t = 0, and for a purely normal relative velocity
    EXPECT_EQ(friction(zero).norm(), 0.0);
    EXPECT_EQ(friction(Vector3(0, 0, 1e-2)).norm(), 0.0);
    // Linear near 0: |F^f| = mu fN x/sqrt(x^2 + eps^2) = (mu fN/eps) x
    // (1 - (x/eps)^2/2 + ...), so relative deviation <= (x/eps)^2/2
    const double eps = par.epsV;
    for (double x : {1e-2*eps, 1e-4*eps})
    {
        const double f = friction(Vector3(x, 0, 0)).norm();
        EXPECT_NEAR(f/x, par.mu*fN/eps, 0.5*std::pow(x/eps, 2)*par.mu*fN/eps + 1e-12*par.mu*fN/eps);
    }
    // Coulomb limit for |dv_t| = 1e3 eps: relative deficit (1e-3)^2/2
    const double f = friction(Vector3(1e3*eps, 0, 0)).norm();
    EXPECT_NEAR(f, par.mu*fN*(1.0 - 0.5e-6), 1e-11*par.mu*fN);
    // Odd in dv_t
    EXPECT_NEAR((friction(Vector3(0, 3*eps, 0)) + friction(Vector3(0, -3*eps, 0))).norm(), 0.0, 1e-15*fN);
}

TEST(friction, rotationEntersAtContactPoint)
{
    // A spins about z through its hinge; B crosses above A's end, so the
    // contact point is xc = (l, 0, 0.95 a) and moves with w x xc = (0, l, 0):
    // friction on A points exactly along -y (x and z parts are round-off)
    const ContactParameters par = parameters(0.5);
    const Segment A = segment(Vector3(0, 0, 0), Vector3(1, 0, 0));
    const Segment B = segment(Vector3(0.5*l, -0.5*l, 1.9*a), Vector3(1, 1, 0));
    const PairContact pc = pairContact(A, B, zero, Vector3(0, 0, 1.0), zero, zero, par);
    const Vector3 fric = -pc.force + pc.fN*pc.n;
    EXPECT_LT(fric.y(), 0.0);
    EXPECT_NEAR(fric.y(), -par.mu*pc.fN*l/std::sqrt(l*l + par.epsV*par.epsV), 1e-12*pc.fN);
    EXPECT_NEAR(fric.x(), 0.0, 1e-14*pc.fN);
    EXPECT_NEAR(fric.z(), 0.0, 1e-14*pc.fN);
}

TEST(wall, planeContact)
{
    const ContactParameters par = parameters(0.0);
    const WallPlane wall{Vector3(0, 0, 0), Vector3(0, 0, 1)};
    // Parallel at height d = 1.2 a: force F(0.2) along +z through the middle
    const Segment A = segment(Vector3(0, 0, 1.2*a), Vector3(1, 0, 0));
    SegmentLoads loads;
    loads.reset(1);
    ASSERT_EQ(addWallLoads({A}, {}, {}, {wall}, {}, par, loads), 1);
    const double F = par.ev.force(0.2);
    EXPECT_NEAR((loads.force[0] - Vector3(0, 0, F)).norm(), 0.0, 1e-15*F);
    // Moment about the centre is zero, so about the hinge it is (l/2 p) x F
    const Vector3 m = (0.5*l*A.p).cross(Vector3(0, 0, F));
    EXPECT_NEAR((loads.torque[0] - m).norm(), 0.0, 1e-15*F*l);

    // Just beyond the cut-off d = (1 + hCut) a (1e-9 a past it, well above
    // the round-off of d/a): nothing
    const Segment far = segment(Vector3(0, 0, (1.0 + par.ev.hCut + 1e-9)*a), Vector3(1, 0, 0));
    EXPECT_FALSE(wallPlaneContact(far, zero, zero, wall, par).active);

    // Axis through the wall: finite, clamped to the full-contact force F(-1)
    const Segment through = segment(Vector3(0, 0, -3*a), Vector3(1, 0, 1));
    const PairContact pc = wallPlaneContact(through, zero, zero, wall, par);
    ASSERT_TRUE(pc.active);
    EXPECT_NEAR(pc.fN, par.ev.force(-1.0), 1e-12*pc.fN);
    EXPECT_TRUE(pc.force.allFinite());

    // Tilted: the lower end touches, the force acts below the start hinge
    const Segment tilted = segment(Vector3(0, 0, 1.5*a), Vector3(1, 0, 1));
    const PairContact pt = wallPlaneContact(tilted, zero, zero, wall, par);
    ASSERT_TRUE(pt.active);
    EXPECT_EQ(pt.sA, 0.0);
    EXPECT_NEAR(pt.fN, par.ev.force(0.5), 1e-14*pt.fN);
    EXPECT_NEAR((pt.point - Vector3(0, 0, 0)).norm(), 0.0, 1e-20);
}

TEST(wall, planeFriction)
{
    // Sliding along +x on the wall: friction along -x, magnitude ~ mu F
    const ContactParameters par = parameters(0.4);
    const WallPlane wall{Vector3(0, 0, 0), Vector3(0, 0, 1)};
    const Segment A = segment(Vector3(0, 0, 1.1*a), Vector3(0, 1, 0));
    const PairContact pc = wallPlaneContact(A, Vector3(1e3*par.epsV, 0, 0), zero, wall, par);
    ASSERT_TRUE(pc.active);
    EXPECT_NEAR(pc.force.x(), -par.mu*pc.fN, 1e-6*par.mu*pc.fN);
    EXPECT_NEAR(pc.force.z(), pc.fN, 1e-15*pc.fN);
}

TEST(wall, edgeContact)
{
    // A wall edge along y (radius 0) at distance 1.3 a below A's axis:
    // gap ratio |G|/a - 1 = 0.3, force on A along +z
    const ContactParameters par = parameters(0.0);
    const Segment A = segment(Vector3(0, 0, 1.3*a), Vector3(1, 0, 0));
    const Segment edge{Vector3(0.4*l, -1.0, 0), Vector3(0, 1, 0), 2.0, 0.0};
    SegmentLoads loads;
    loads.reset(1);
    ASSERT_EQ(addWallLoads({A}, {}, {}, {}, {edge}, par, loads), 1);
    const double F = par.ev.force(0.3);
    EXPECT_NEAR((loads.force[0] - Vector3(0, 0, F)).norm(), 0.0, 1e-14*F);
    // Acts at x = 0.4 l: moment about the hinge (0.4 l, 0, -1.3a.. ) x F
    const Vector3 m = Vector3(0.4*l, 0, 0).cross(Vector3(0, 0, F));
    EXPECT_NEAR((loads.torque[0] - m).norm(), 0.0, 1e-13*F*l);
    // Far edge: nothing
    const Segment farEdge{Vector3(0.4*l, -1.0, -2.0*a), Vector3(0, 1, 0), 2.0, 0.0};
    loads.reset(1);
    EXPECT_EQ(addWallLoads({A}, {}, {}, {}, {farEdge}, par, loads), 0);
    EXPECT_EQ(loads.force[0].norm(), 0.0);
}

TEST(excludedVolume, systemBalance)
{
    // Many fibers in a cluster, all pairs within 3 a listed by hand (O(N^2)):
    // total force and total moment about the origin vanish (internal forces
    // only). Round-off: sum of ~P terms of size F_max |x|, 1e-15 relative each
    std::mt19937 gen(21);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    ContactParameters par = parameters(0.3);
    std::vector<Segment> seg;
    std::vector<Vector3> v, w;
    for (int k = 0; k < 200; ++k)
    {
        seg.push_back(segment(0.5*l*Vector3(U(gen), U(gen), U(gen)), Vector3(U(gen), U(gen), U(gen))));
        v.push_back(1e-3*Vector3(U(gen), U(gen), U(gen)));
        w.push_back(10.0*Vector3(U(gen), U(gen), U(gen)));
    }
    std::vector<NeighbourPair> pairs;
    for (int i = 0; i < 200; ++i)
    for (int j = i + 1; j < 200; ++j)
    {
        pairs.push_back(NeighbourPair{i, j, zero});
    }
    SegmentLoads loads;
    loads.reset(seg.size());
    const int nActive = addContactLoads(seg, v, w, pairs, par, loads);
    EXPECT_GT(nActive, 200);
    Vector3 fSum = zero, mSum = zero;
    double fAbs = 0.0;
    for (std::size_t k = 0; k < seg.size(); ++k)
    {
        fSum += loads.force[k];
        mSum += loads.torque[k] + seg[k].x0.cross(loads.force[k]);
        fAbs += loads.force[k].norm();
    }
    EXPECT_LE(fSum.norm(), 1e-14*fAbs);
    EXPECT_LE(mSum.norm(), 1e-14*fAbs*l);
}

TEST(excludedVolume, pairForceContinuousAtCutoffDistance)
{
    // Parallel fibers at axis distance (2 + hCut) a (1 -+ 1e-9): just outside
    // nothing; just inside a force of the order of the slope times the
    // gap-ratio step x = 1e-9 (2 + hCut) (continuity, see continuousAtCutoff)
    const ContactParameters par = parameters(0.0);
    const double dc = par.ev.cutoffDistance(a, a, a);
    const Segment A = segment(Vector3(0, 0, 0), Vector3(1, 0, 0));
    const Segment out = segment(Vector3(0, dc*(1.0 + 1e-9), 0), Vector3(1, 0, 0));
    const Segment in = segment(Vector3(0, dc*(1.0 - 1e-9), 0), Vector3(1, 0, 0));
    EXPECT_FALSE(pairContact(A, out, zero, zero, zero, zero, par).active);
    const PairContact pc = pairContact(A, in, zero, zero, zero, zero, par);
    ASSERT_TRUE(pc.active);
    const double x = 1e-9*dc/a;
    const double slope = par.ev.Aev*par.ev.Bev*std::exp(-par.ev.Bev*par.ev.hCut);
    EXPECT_NEAR(pc.fN, slope*x, 1e-3*slope*x);
    // Parallel contact acts at the middle: no moment about A's centre
    EXPECT_NEAR(pc.sA, 0.5*l, 1e-12*l);
}
