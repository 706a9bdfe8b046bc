/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Hydrodynamic models (MODEL.md "beadChain", "slenderBody"): the
    resistance matrices reproduce the defining sums/integrals for arbitrary
    (v, w) and flow; bead layout rule; slender-body calibration. Exact
    algebra: tolerance 1e-12 relative.

\*---------------------------------------------------------------------------*/

#include "hydrodynamics/BeadChain.H"
#include "hydrodynamics/SlenderBody.H"
#include "flow/AnalyticFlows.H"
#include "integrate/FiberStepper.H"
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <random>

using namespace fiberCore;

namespace
{
    void applyR(const SegmentResistance& R, const Vector3& v, const Vector3& w,
        Vector3& F, Vector3& T)
    {
        F = R.fF - R.Rvv*v - R.Rvw*w;
        T = R.fT - R.Rwv*v - R.Rww*w;
    }

    std::vector<FlowSample> samplesFor(const Vector3& x0, const Vector3& p,
        const double* s, int n, std::mt19937& rng)
    {
        // Non-uniform flow and viscosity per sample (arbitrary values)
        std::uniform_real_distribution<double> U(-1, 1);
        std::vector<FlowSample> fs(n);
        for (int j = 0; j < n; ++j)
        {
            fs[j].u = Vector3(U(rng), U(rng), U(rng)) + (x0 + s[j]*p);
            fs[j].Omega = Vector3(U(rng), U(rng), U(rng));
            fs[j].eta = 1.5 + U(rng);
        }
        return fs;
    }
}


TEST(BeadChain, LayoutRule)
{
    BeadChain b;
    SampleLayout lay;
    // Integer l/d: s_j = (j - 1/2) d per segment
    const double l1[] = {3.0, 2.0};
    b.layout(l1, 2, 1.0, lay);
    ASSERT_EQ(lay.nSamples(), 5);
    EXPECT_EQ(lay.begin[1], 3);
    EXPECT_DOUBLE_EQ(lay.s[0], 0.5);
    EXPECT_DOUBLE_EQ(lay.s[2], 2.5);
    EXPECT_DOUBLE_EQ(lay.s[3], 0.5);
    // rp 10 in 8 segments of 1.25 d: 10 evenly spaced beads per fiber; the
    // beads at 2.5 and 7.5 lie on hinges: half to each segment
    std::vector<double> l8(8, 1.25);
    b.layout(l8.data(), 8, 1.0, lay);
    ASSERT_EQ(lay.nSamples(), 12);
    double S0 = 0;
    std::vector<std::pair<double, double>> S;
    for (int i = 0; i < 8; ++i)
    {
        EXPECT_GT(lay.begin[i + 1], lay.begin[i]);   // every segment has one
        for (int q = lay.begin[i]; q < lay.begin[i + 1]; ++q)
        {
            EXPECT_GE(lay.s[q], 0);
            EXPECT_LE(lay.s[q], 1.25);
            EXPECT_EQ(lay.weight[q], (lay.s[q] == 0 || lay.s[q] == 1.25) ? 0.5 : 1.0);
            S.emplace_back(S0 + lay.s[q], lay.weight[q]);
        }
        S0 += 1.25;
    }
    // Merged: bead k at k + 1/2 with weight 1
    std::vector<double> w(10, 0.0);
    for (const auto& Sw : S)
    {
        const int k = int(std::lround(Sw.first - 0.5));
        ASSERT_GE(k, 0);
        ASSERT_LT(k, 10);
        EXPECT_NEAR(Sw.first, k + 0.5, 1e-14);
        w[k] += Sw.second;
    }
    for (int k = 0; k < 10; ++k)
    {
        EXPECT_EQ(w[k], 1.0) << "bead " << k;
    }
    EXPECT_EQ(BeadChain::nBeads(10.4, 1.0), 10);
    EXPECT_EQ(BeadChain::nBeads(0.3, 1.0), 1);
    // A segment shorter than the spacing without a bead gets one
    const double l3[] = {2.0, 0.2, 2.0};
    b.layout(l3, 3, 1.0, lay);
    EXPECT_EQ(lay.begin[2] - lay.begin[1], 1);
}


TEST(BeadChain, LayoutIsMirrorSymmetric)
{
    // The reversed chain gets the mirrored layout: segment N-1-i holds
    // l_i - s at the same weights, in reverse order (beads on hinges
    // shared); before, a bead on a hinge went to the later segment
    BeadChain b;
    const std::vector<std::vector<double>> chains =
    {
        std::vector<double>(16, 2.5), std::vector<double>(8, 1.25),
        {3.0, 2.0}, {1.5, 1.5, 1.5}, {2.0, 0.2, 2.0}, {0.7, 2.3, 1.1, 3.4}
    };
    for (const std::vector<double>& l : chains)
    {
        const int N = int(l.size());
        const std::vector<double> r(l.rbegin(), l.rend());
        SampleLayout fwd, rev;
        b.layout(l.data(), N, 1.0, fwd);
        b.layout(r.data(), N, 1.0, rev);
        ASSERT_EQ(fwd.nSamples(), rev.nSamples());
        for (int i = 0; i < N; ++i)
        {
            const int j = N - 1 - i;
            const int n = fwd.begin[i + 1] - fwd.begin[i];
            ASSERT_EQ(n, rev.begin[j + 1] - rev.begin[j]) << "segment " << i;
            for (int q = 0; q < n; ++q)
            {
                const int a = fwd.begin[i] + q;
                const int c = rev.begin[j + 1] - 1 - q;
                EXPECT_NEAR(rev.s[c], l[i] - fwd.s[a], 1e-12*l[i]);
                EXPECT_EQ(rev.weight[c], fwd.weight[a]);
            }
        }
    }
}


TEST(BeadChain, BowedFiberInCompressionKeepsItsMirrorSymmetry)
{
    // 16 segments at l/d 2.5 (beads on every other hinge) along the
    // compression axis y of planar extension, bowed symmetrically in x
    // about its middle, centred at the origin: the problem is symmetric
    // under y -> -y, so the chord x_N - x_0 stays along y (its x part is
    // round-off: a few eps L per step); before the shared beads, the
    // layout was not symmetric and the chord tilted
    BeadChain hydro;
    StepperSettings set;
    const int N = 16;
    const double l = 2.5e-4, d = 1e-4;
    std::vector<Vector3> dirs;
    for (int i = 0; i < N; ++i)
    {
        const double phi = 1e-3*(i - 0.5*(N - 1));
        dirs.emplace_back(std::sin(phi), std::cos(phi), 0);
    }
    Vector3 chord = Vector3::Zero();
    for (const Vector3& p : dirs)
    {
        chord += l*p;
    }
    FiberSet fs;
    fs.addFiber(-0.5*chord, dirs, std::vector<double>(N, l),
        FiberMaterial{d, 1e9, 0});
    PlanarExtensionFlow flow(10.0, 1.0);
    FiberStepper st(hydro, set, N);
    const double L = N*l;
    double worst = 0;
    for (int n = 0; n < 200; ++n)
    {
        ASSERT_TRUE(st.step(fs, flow, n*1e-4, 1e-4).ok());
        const Vector3 c = fs.x[N] - fs.x[0];
        worst = std::max(worst, std::abs(c.x())/L);
    }
    EXPECT_LT(worst, 1e-12) << "the chord tilted by " << worst << " L";
}


TEST(BeadChain, ResistanceMatchesBeadSums)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-1, 1);
    BeadChain b;
    const double d = 0.4, a = 0.2;
    const Vector3 x0(0.1, 0.2, 0.3);
    const Vector3 p = Vector3(1, 2, -1).normalized();
    const double s[] = {0.2, 0.6, 1.0};
    const std::vector<FlowSample> fl = samplesFor(x0, p, s, 3, rng);
    SegmentResistance R;
    b.resistance(p, 1.2, 5.0, d, s, nullptr, 3, fl.data(), R);
    for (int trial = 0; trial < 5; ++trial)
    {
        const Vector3 v(U(rng), U(rng), U(rng)), w(U(rng), U(rng), U(rng));
        Vector3 F0 = Vector3::Zero(), T0 = Vector3::Zero();
        for (int j = 0; j < 3; ++j)
        {
            const Vector3 r = s[j]*p;
            const Vector3 Fj = 6*M_PI*fl[j].eta*a*(fl[j].u - v - w.cross(r));
            F0 += Fj;
            T0 += 8*M_PI*fl[j].eta*a*a*a*(fl[j].Omega - w) + r.cross(Fj);
        }
        Vector3 F, T;
        applyR(R, v, w, F, T);
        EXPECT_LT((F - F0).norm(), 1e-12*F0.norm());
        EXPECT_LT((T - T0).norm(), 1e-12*T0.norm());
    }
}


TEST(SlenderBody, ResistanceMatchesQuadrature)
{
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> U(-1, 1);
    SlenderBody sb(3);
    const double d = 0.1, l = 1.5, L = 6.0;
    const Vector3 x0(0.1, 0.2, 0.3);
    const Vector3 p = Vector3(-1, 2, 0.5).normalized();
    SampleLayout lay;
    sb.layout(&l, 1, d, lay);
    ASSERT_EQ(lay.nSamples(), 3);
    const std::vector<FlowSample> fl = samplesFor(x0, p, lay.s.data(), 3, rng);
    SegmentResistance R;
    sb.resistance(p, l, L, d, lay.s.data(), lay.weight.data(), 3, fl.data(), R);
    const double rp = L/d;
    const double zperp = 4*M_PI/(std::log(2*rp) + 0.5);
    const double zpar = 2*M_PI/(std::log(2*rp) - 0.5);
    const double re = 1.24*rp/std::sqrt(std::log(rp));
    const double bprime = zperp*L*L/(6*(re*re - 1));
    const Matrix3 Z = zpar*p*p.transpose()
        + zperp*(Matrix3::Identity() - p*p.transpose());
    double wsum = 0;
    for (int trial = 0; trial < 5; ++trial)
    {
        const Vector3 v(U(rng), U(rng), U(rng)), w(U(rng), U(rng), U(rng));
        Vector3 F0 = Vector3::Zero(), T0 = Vector3::Zero();
        wsum = 0;
        for (int q = 0; q < 3; ++q)
        {
            const Vector3 r = lay.s[q]*p;
            const double wq = lay.weight[q]*fl[q].eta;
            const Vector3 f = wq*Z*(fl[q].u - v - w.cross(r));
            F0 += f;
            T0 += r.cross(f) + wq*bprime*(fl[q].Omega - w);
            wsum += lay.weight[q];
        }
        Vector3 F, T;
        applyR(R, v, w, F, T);
        EXPECT_LT((F - F0).norm(), 1e-12*F0.norm());
        EXPECT_LT((T - T0).norm(), 1e-12*T0.norm());
    }
    EXPECT_NEAR(wsum, l, 1e-14);                  // Gauss weights sum to l
    EXPECT_NEAR(SlenderBody::lambda(rp), (re*re - 1)/(re*re + 1), 1e-15);
}


TEST(Hydrodynamics, ResistanceIsSymmetricPositive)
{
    // Stokes drag dissipates: the 6x6 resistance about the hinge is
    // symmetric positive definite for both models
    BeadChain b;
    SlenderBody sb;
    const Vector3 p = Vector3(1, 1, 0.3).normalized();
    for (const HydrodynamicModel* h :
        {static_cast<const HydrodynamicModel*>(&b),
         static_cast<const HydrodynamicModel*>(&sb)})
    {
        const double l = 4.0, d = 1.0;
        SampleLayout lay;
        h->layout(&l, 1, d, lay);
        std::vector<FlowSample> fl(lay.nSamples());
        for (auto& f : fl) f.eta = 2.0;
        SegmentResistance R;
        h->resistance(p, l, 12.0, d, lay.s.data(), lay.weight.data(),
            lay.nSamples(), fl.data(), R);
        Eigen::Matrix<double, 6, 6> A;
        A << R.Rvv, R.Rvw, R.Rwv, R.Rww;
        EXPECT_LT((A - A.transpose()).norm(), 1e-12*A.norm()) << h->name();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(A);
        EXPECT_GT(es.eigenvalues().minCoeff(), 0) << h->name();
    }
}
