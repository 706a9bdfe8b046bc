/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Implicit contacts (docs/core-contact.md "Implicit contacts"): the
    linearised response is the derivative of the force law; a stiff pair
    pressed together far beyond the explicit limit (k dt/zeta ~ 1e3) settles
    at the overlap of the force law without overshoot, where the explicit
    treatment at the same step oscillates and grows; semi-implicit friction
    on a moving wall at mu fN/(zeta epsV) >> 1 keeps the slip of one sign
    (no chatter) and the axial spin below the friction moment's bound.

\*---------------------------------------------------------------------------*/

#include "contact/PairContact.H"
#include "contact/WallContact.H"
#include "integrate/FiberStepper.H"
#include "hydrodynamics/BeadChain.H"
#include "flow/AnalyticFlows.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace fiberCore;

namespace
{

constexpr double a = 1e-4;
constexpr double l = 4e-4;
constexpr double eta = 10.0;

ContactParameters law(const double Aev)
{
    ContactParameters par;
    par.ev.Aev = Aev;
    par.ev.Bev = 10.0;
    par.ev.hCut = std::log(1e3)/10.0;
    return par;
}

// Two parallel fibers of 3 segments along x, B at height z above A, with
// the end caps of neighbouring segments at the full distance (a pair of
// fibers of one segment each: nSeg 1). (A
// crossed pair pushed at the crossing is a statically unstable
// equilibrium: a tilt of B slides the contact point along it, and the
// push and the contact force make a couple that grows the tilt)
FiberSet parallelPair(const double z, const int nSeg)
{
    FiberSet fs;
    const FiberMaterial m{2*a, 1e9, 0};
    const double x0 = -0.5*nSeg*l;
    fs.addStraightFiber(Vector3(x0, 0, 0), Vector3(1, 0, 0), nSeg*l, nSeg, m);
    fs.addStraightFiber(Vector3(x0, 0, z), Vector3(1, 0, 0), nSeg*l, nSeg, m);
    return fs;
}

// The pairs of the two fibers (segments 0..n-1 and n..2n-1)
std::vector<NeighbourPair> allPairs(const int n)
{
    std::vector<NeighbourPair> pairs;
    for (int i = 0; i < n; ++i)
    {
        for (int j = n; j < 2*n; ++j)
        {
            pairs.push_back({i, j, Vector3::Zero()});
        }
    }
    return pairs;
}

// Axis distance of the middle segments (centres)
double axisDistance(const FiberSet& fs)
{
    const int n = fs.nSegments(0);
    std::vector<Segment> s;
    fs.toSegments(s);
    return (s[n + n/2].centre() - s[n/2].centre()).norm();
}

// Run the pressed pair nSteps with push F0 (on B along -z, on A along +z
// at the middle of each segment, F0/3 each); returns the distances of the
// middle segments per step
std::vector<double> pressedPair
(
    const int nSeg,
    const bool implicit,
    const double F0,
    const double Aev,
    const double dt,
    const int nSteps
)
{
    UniformFlow rest(Vector3::Zero(), eta);
    BeadChain hydro;
    StepperSettings set;
    FiberStepper stepper(hydro, set, nSeg);
    FiberSet fs = parallelPair(2*a, nSeg);
    ContactParameters par = law(Aev);
    par.implicit = implicit;
    par.dt = dt;
    const std::vector<NeighbourPair> pairs = allPairs(nSeg);
    std::vector<Segment> segs;
    SegmentLoads loads;
    std::vector<double> dist;
    for (int n = 0; n < nSteps; ++n)
    {
        fs.toSegments(segs);
        loads.reset(fs.nSegments());
        if (implicit)
        {
            loads.resetResponse(fs.nSegments());
        }
        addContactLoads(segs, fs.v, fs.w, pairs, par, loads);
        // (ramped over 20 steps: a step load of 300 Aev would move the
        // fiber ~100 a in the first step against the stiffness at first
        // touch, which no linearisation holds)
        const double F = F0*std::min(1.0, (n + 1)/20.0);
        // (central: along the line of the centres; a push of fixed
        // direction would roll B off A, a statically unstable equilibrium)
        for (int k = 0; k < nSeg; ++k)
        {
            const int j = k + nSeg;
            const Vector3 e = (segs[j].centre() - segs[k].centre()).normalized();
            loads.add(k, 0.5*l*segs[k].p, (F/nSeg)*e);
            loads.add(j, 0.5*l*segs[j].p, -(F/nSeg)*e);
        }
        const SolveStatus st = stepper.step(fs, rest, n*dt, dt, &loads);
        if (!st.ok())
        {
            break;
        }
        dist.push_back(axisDistance(fs));
        if (!std::isfinite(dist.back()) || std::abs(dist.back()) > 1)
        {
            break;
        }
    }
    return dist;
}

} // End anonymous namespace


TEST(implicitContact, responseIsTheForceDerivative)
{
    // A segment near a wall moved by dt (v, w): the change of the wall
    // force equals -C (v + w x r) dt/dt to first order; the remainder is
    // second order (halving the move quarters it, within 10 %)
    ContactParameters par = law(1e-6);
    par.implicit = true;
    par.dt = 1.0;
    const WallPlane wall{Vector3::Zero(), Vector3(0, 0, 1)};
    const Segment A{Vector3(0, 0, 1.3*a), Vector3(1, 0, 0.05).normalized(),
        l, a};
    const PairContact pc0 = wallPlaneContact(A, Vector3::Zero(),
        Vector3::Zero(), wall, par);
    ASSERT_TRUE(pc0.active);
    const Matrix3 C = contactResponse(pc0, 1.0, 1.0);
    const Vector3 v(1e-7, 2e-7, -4e-7);
    const Vector3 w(0.0, 0.002, 0.001);
    double err[2];
    for (int q = 0; q < 2; ++q)
    {
        const double s = q == 0 ? 1.0 : 0.5;
        Segment B = A;
        B.x0 += s*v;
        B.p = (A.p + s*w.cross(A.p)).normalized();
        const PairContact pc1 = wallPlaneContact(B, Vector3::Zero(),
            Vector3::Zero(), wall, par);
        const Vector3 predicted = -C*(s*(v + w.cross(pc0.point - A.x0)));
        err[q] = (pc1.force - pc0.force - predicted).norm();
        EXPECT_LT(err[q], 0.05*predicted.norm());
    }
    EXPECT_NEAR(err[0]/err[1], 4.0, 0.4);
}


TEST(implicitContact, stiffPairSettlesAtTheLawsOverlap)
{
    // Two parallel chains of 3 segments pressed together, push F0 = 300 Aev
    // per segment: the contact stiffness there is k = Bev F0/a, the drag
    // of a segment ~ zeta = 3 pi eta l; dt is chosen so that
    // k dt/zeta ~ 1e3 (the explicit limit is ~1). 9 pairs: the end caps of
    // neighbouring segments are within the cut-off, and axial sliding
    // couples through their turning normals
    const double Aev = eta*1.0*l*l;
    const double F0 = 300*Aev;
    const double zeta = 3*M_PI*eta*l;
    const double k = 10*F0/a;
    const double dt = 1e3*zeta/k;
    const std::vector<double> dImp = pressedPair(3, true, 3*F0, Aev, dt, 400);
    ASSERT_EQ(dImp.size(), 400u);

    // Reference: the explicit treatment at a stable step (k dt/zeta = 0.2)
    // run to rest. The implicit steady state is the force law's own (the
    // response vanishes at rest): equal to 1e-6 a (the reference's own
    // convergence, decay e^-0.2 per step over 5000 steps of the softest
    // pair, measured 1e-9 a between its last steps)
    const std::vector<double> dRef =
        pressedPair(3, false, 3*F0, Aev, 2e-4*dt, 5000);
    ASSERT_EQ(dRef.size(), 5000u);
    EXPECT_NEAR(dImp.back(), dRef.back(), 1e-6*a);
    EXPECT_NEAR(dImp[399], dImp[398], 1e-9*a);

    // Within the law's overlap under F0 (the end caps carry part of it)
    const double delta = law(Aev).ev.overlapUnderLoad(F0, a);
    EXPECT_GE(dImp.back(), 2*a - delta);

    // No growing oscillation after the ramp: the step-to-step change
    // decays (amplification factor in (0, 1))
    double first = 0;
    double last = 0;
    for (std::size_t n = 21; n < dImp.size(); ++n)
    {
        const double c = std::abs(dImp[n] - dImp[n - 1]);
        if (n < 31)
        {
            first = std::max(first, c);
        }
        if (n >= 390)
        {
            last = std::max(last, c);
        }
    }
    EXPECT_LE(last, first + 1e-12*a);

    // The explicit treatment at the implicit step: it leaves the physical
    // range (oscillates through the other fiber or beyond the cut-off)
    const std::vector<double> dExp = pressedPair(3, false, 3*F0, Aev, dt, 400);
    double worst = 0;
    for (const double d : dExp)
    {
        worst = std::max(worst, std::abs(d - dRef.back()));
    }
    EXPECT_GT(worst, a);
}


TEST(implicitContact, frictionOnAMovingWallDoesNotChatter)
{
    // A one-segment fiber pressed on a wall that slides at U along x: the
    // friction drags it; mu fN/(zeta epsV) = 100, far in the range where
    // explicit friction chatters. Implicit: the slip keeps one sign after
    // the first step, the spin w.p stays below the bound of the friction
    // moment mu fN a over the axial rotational resistance, and the
    // explicit treatment at the same step flips the slip's sign
    const double Aev = eta*1.0*l*l;
    const double F0 = 10*Aev;
    const double zeta = 3*M_PI*eta*l;
    const double mu = 0.5;
    // (slower than the friction can drag the fiber: it sticks)
    const double U = 0.3*mu*F0/zeta;
    const double epsV = mu*F0/(100*zeta);
    const double dt = 0.01*l/U;
    UniformFlow rest(Vector3::Zero(), eta);
    BeadChain hydro;
    StepperSettings set;

    for (const bool implicit : {true, false})
    {
        FiberStepper stepper(hydro, set, 1);
        FiberSet fs;
        fs.addFiber(Vector3(0, -0.5*l, a), {Vector3(0, 1, 0)}, {l},
            FiberMaterial{2*a, 1e9, 0});
        ContactParameters par = law(Aev);
        par.mu = mu;
        par.epsV = epsV;
        par.implicit = implicit;
        par.dt = dt;
        const WallPlane wall{Vector3::Zero(), Vector3(0, 0, 1),
            Vector3(U, 0, 0)};
        std::vector<Segment> segs;
        SegmentLoads loads;
        int flips = 0;
        double lastSlip = 0;
        double maxSpin = 0;
        double betaAxial = 0;
        for (int n = 0; n < 200; ++n)
        {
            fs.toSegments(segs);
            loads.reset(1);
            if (implicit)
            {
                loads.resetResponse(1);
            }
            addWallLoads(segs, fs.v, fs.w, {wall}, {}, par, loads);
            loads.add(0, 0.5*l*segs[0].p, Vector3(0, 0, -F0));
            ASSERT_TRUE(stepper.step(fs, rest, n*dt, dt, &loads).ok());
            const Vector3 xc = segs[0].centre() - a*wall.normal;
            const double slip =
                (fs.v[0] + fs.w[0].cross(xc - segs[0].x0) - wall.velocity).x();
            if (n > 2 && slip*lastSlip < 0)
            {
                ++flips;
            }
            lastSlip = slip;
            maxSpin = std::max(maxSpin, std::abs(fs.w[0].dot(segs[0].p)));
            if (n == 0)
            {
                const Matrix3& Rww = stepper.system().R[0].Rww;
                betaAxial = segs[0].p.dot(Rww*segs[0].p);
            }
        }
        if (implicit)
        {
            EXPECT_EQ(flips, 0);
            // Bound |w.p| <= |Omega| + |M_c.p|/beta_axial, Omega = 0 here,
            // |M_c.p| <= mu F a (friction on the surface), with 1 % for
            // the normal force's variation about F0
            if (betaAxial > 0)
            {
                EXPECT_LE(maxSpin, 1.01*mu*F0*a/betaAxial);
            }
        }
        else
        {
            EXPECT_GT(flips, 10);
        }
    }
}


// ************************************************************************* //
