/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The planar (2-D) Folgar-Tucker form and the closure-free option
    (BrownianOrientation) of the C_I fit (docs/model.md "Folgar-Tucker and
    the C_I fit"): planar closure limits, the exact solution with
    lambda = 0 (rigid rotation by W and rotary-diffusion decay,
    exp(-6 D_r t) in 3-D, exp(-4 D_r t) in 2-D) for the closures and the
    ensemble, Jeffery's exact in-plane rotation at D_r = 0, the closure bias
    of the steady A11 in shear, and the recovery of C_I = 0.005 by the
    planar closure fit and by the closure-free fit. Each test states where
    its tolerance comes from.

\*---------------------------------------------------------------------------*/

#include "orientation/BrownianOrientation.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <random>

using namespace fiberCore;
using namespace fiberCore::FolgarTucker;
namespace BO = fiberCore::BrownianOrientation;

namespace
{
    const Vector3 ez(0, 0, 1);

    //- Simple shear u = (gdot y, 0, 0): L_01 = gdot
    VelocityGradient shear(double gdot)
    {
        return [gdot](double)
        {
            Matrix3 L = Matrix3::Zero();
            L(0, 1) = gdot;
            return L;
        };
    }

    std::vector<double> sampleTimes(double dtOut, int n)
    {
        std::vector<double> t(n);
        for (int k = 0; k < n; ++k)
        {
            t[k] = (k + 1)*dtOut;
        }
        return t;
    }

    double maxAbs(const Matrix3& M)
    {
        return M.cwiseAbs().maxCoeff();
    }

    //- Rotation exp(W t) of simple shear gdot = 1 (W_01 = 1/2, W_10 = -1/2)
    Matrix3 shearRotation(double t)
    {
        const double a = 0.5*t;
        Matrix3 R = Matrix3::Identity();
        R(0, 0) = std::cos(a);
        R(0, 1) = std::sin(a);
        R(1, 0) = -std::sin(a);
        R(1, 1) = std::cos(a);
        return R;
    }

    //- N random unit vectors, isotropic in 3-D or (planar) in the x-y plane
    std::vector<Vector3> randomDirections(int N, bool planar, unsigned seed)
    {
        std::mt19937_64 gen(seed);
        std::normal_distribution<double> g;
        std::vector<Vector3> p(N);
        for (Vector3& q : p)
        {
            q = Vector3(g(gen), g(gen), planar ? 0.0 : g(gen)).normalized();
        }
        return p;
    }
}


TEST(PlanarFolgarTucker, ClosureLimits)
{
    // Exact algebra (1e-14: round-off of O(1) numbers): both planar
    // closures give p p^T (p.D p) for A = p p^T in the plane (det_2 A = 0,
    // f = 1), and the hybrid gives the planar isotropic A4:D =
    // (1/8)(tr(D) P + 2 D) = D/4 at A = P/2 (f = 1 - 4/4 = 0), D traceless.
    Matrix3 D = Matrix3::Zero();
    D(0, 0) = 0.3; D(1, 1) = -0.3; D(0, 1) = D(1, 0) = 0.7;
    const Vector3 p = Vector3(0.6, -0.8, 0);
    const Matrix3 A = p*p.transpose();
    const Matrix3 exact = A*(p.dot(D*p));
    EXPECT_LT(maxAbs(closeA4DPlanar(A, D, ez, Closure::quadratic) - exact), 1e-14);
    EXPECT_LT(maxAbs(closeA4DPlanar(A, D, ez, Closure::hybrid) - exact), 1e-14);
    Matrix3 P = Matrix3::Identity();
    P(2, 2) = 0;
    EXPECT_LT(maxAbs(closeA4DPlanar(0.5*P, D, ez, Closure::hybrid) - 0.25*D), 1e-14);
}


TEST(PlanarFolgarTucker, DiffusionDecayExact)
{
    // lambda = 0: no closure term, and the deviator B = A - P/2 (2-D) or
    // A - Id/3 (3-D) obeys dB/dt = W B - B W - 4 D_r B (6 D_r B), so
    // B(t) = exp(-4 D_r t) R B0 R^T (exp(-6 D_r t) ...), R = exp(W t),
    // D_r = C_I gdot. RK4 with gdot dt = 0.01 on rates O(1): global error
    // ~ t dt^4 ~ 1e-7 t/1e3... below 1e-10 over t = 20: tolerance 1e-9.
    const double CI = 0.02;
    const std::vector<double> t = {1, 5, 20};
    Matrix3 P = Matrix3::Identity();
    P(2, 2) = 0;
    Matrix3 A02 = Matrix3::Zero();
    A02(0, 0) = 0.9; A02(1, 1) = 0.1; A02(0, 1) = A02(1, 0) = 0.2;
    Matrix3 A03;
    A03 << 0.6, 0.1, 0.05,
           0.1, 0.3, -0.1,
           0.05, -0.1, 0.1;
    for (Closure c : {Closure::quadratic, Closure::hybrid})
    {
        const std::vector<Matrix3> A2 =
            integrate(A02, shear(1.0), 0, 20, 2000, CI, 0.0, c, t, ez);
        const std::vector<Matrix3> A3 =
            integrate(A03, shear(1.0), 0, 20, 2000, CI, 0.0, c, t);
        for (std::size_t k = 0; k < t.size(); ++k)
        {
            const Matrix3 R = shearRotation(t[k]);
            const Matrix3 e2 = 0.5*P
              + std::exp(-4*CI*t[k])*R*(A02 - 0.5*P)*R.transpose();
            const Matrix3 e3 = Matrix3::Identity()/3.0
              + std::exp(-6*CI*t[k])*R*(A03 - Matrix3::Identity()/3.0)*R.transpose();
            EXPECT_LT(maxAbs(A2[k] - e2), 1e-9) << "planar, t = " << t[k];
            EXPECT_LT(maxAbs(A3[k] - e3), 1e-9) << "3-D, t = " << t[k];
        }
    }
}


TEST(PlanarFolgarTucker, RecoversCINoiseFree)
{
    // The planar hybrid fit on data from the same integrator (rp 10, shear
    // gdot = 1, A0 = P/2, 40 samples on (0, 20]): S = 0 at 0.005, so only
    // the golden-section tolerance 1e-7 relative remains: tolerance 1e-6.
    const double lambda = shapeFactor(10.0);
    Matrix3 A0 = Matrix3::Identity()/2.0;
    A0(2, 2) = 0;
    const std::vector<double> t = sampleTimes(0.5, 40);
    const std::vector<Matrix3> A = integrate(A0, shear(1.0), 0, 20, 2000,
        0.005, lambda, Closure::hybrid, t, ez);
    const FitResult r = fitCI(t, A, A0, shear(1.0), 0, 2000, lambda,
        Closure::hybrid, 0.1, 1e-7, 10, ez);
    std::printf("planar hybrid: CI = %.10f, residual %.3e, A_xx(20) = %.6f, "
        "A_zz = %.1e\n", r.CI, r.residual, A.back()(0, 0), A.back()(2, 2));
    EXPECT_NEAR(r.CI, 0.005, 1e-6*0.005);
    EXPECT_EQ(A.back()(2, 2), 0.0);
}


TEST(ClosureFree, JefferyExactAtZeroDiffusion)
{
    // D_r = 0, one in-plane member: Jeffery's closed form in shear (gdot 1,
    // effective rp = 10), p(t) ~ (rp cos(w t), -sin(w t)) from p0 = e_x,
    // w = rp/(rp^2 + 1). RK4 with h = 0.01 on rates <= 1: error per step
    // ~ h^5/120, over 4000 steps ~ 1e-10, plus the normalisation (exact
    // direction): tolerance 1e-8 on A. In 3-D the same member out of the
    // plane is checked against the closure FT with A0 = p p^T (both
    // exact for a delta distribution, both RK4): tolerance 1e-8.
    const double rp = 10;
    const double lambda = shapeFactor(rp);
    const double w = rp/(rp*rp + 1);
    const std::vector<double> t = {5, 10, 20, 40};
    BO::Options o;
    o.lambda = lambda;
    o.maxStep = 0.01;
    o.planeNormal = ez;
    const std::vector<Matrix3> A = BO::integrate({Vector3(1, 0, 0)}, {1.0},
        shear(1.0), [](double) { return 0.0; }, 0, t, o);
    double err = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
    {
        const Vector3 p =
            Vector3(rp*std::cos(w*t[k]), -std::sin(w*t[k]), 0).normalized();
        err = std::max(err, maxAbs(A[k] - p*p.transpose()));
    }
    std::printf("planar Jeffery at D_r = 0: max |A - p p^T| = %.3e\n", err);
    EXPECT_LT(err, 1e-8);

    o.planeNormal = Vector3::Zero();
    const Vector3 p0 = Vector3(0.3, -0.4, 0.5).normalized();
    const std::vector<Matrix3> A3 = BO::integrate({p0}, {1.0}, shear(1.0),
        [](double) { return 0.0; }, 0, t, o);
    const std::vector<Matrix3> F3 = integrate(p0*p0.transpose(), shear(1.0),
        0, 40, 4000, 0.0, lambda, Closure::quadratic, t);
    double err3 = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
    {
        err3 = std::max(err3, maxAbs(A3[k] - F3[k]));
    }
    std::printf("3-D Jeffery at D_r = 0: max |A - A_FT| = %.3e\n", err3);
    EXPECT_LT(err3, 1e-8);
}


TEST(ClosureFree, DiffusionDecay)
{
    // lambda = 0 in shear (gdot 1, C_I = 0.05, D_r = 0.05): A - P/2 decays
    // as exp(-4 D_r t) and A - Id/3 as exp(-6 D_r t), rotated by
    // R = exp(W t) (DiffusionDecayExact), from all members along e_x
    // (M = 5000). 2-D: rotation and diffusion on the circle commute and
    // both substeps are exact, so only the sampling error remains; 3-D: the
    // diffusion step's bias O((D_r h)^2) per step, ~ D_r^2 h t = 1.3e-4 at
    // t = 5, h = 0.01. Sampling: std of a component of A is
    // sqrt(var(p_i p_j)/M) <= 0.5/sqrt(M) = 7.1e-3; tolerance 4 sigma
    // (2.8e-2) plus the bias. The mean of 3 times x 6 components is also
    // checked against 4 sigma/sqrt(18).
    const double Dr = 0.05;
    const std::vector<double> t = {1, 2.5, 5};
    const int M = 5000;
    BO::Options o;
    o.lambda = 0;
    o.maxStep = 0.01;
    o.replicas = M;
    o.antithetic = false;      // M independent members
    o.seed = 7;
    const double sigma = 0.5/std::sqrt(double(M));
    Matrix3 P = Matrix3::Identity();
    P(2, 2) = 0;
    for (bool planar : {true, false})
    {
        o.planeNormal = planar ? ez : Vector3::Zero();
        const std::vector<Matrix3> A = BO::integrate({Vector3(1, 0, 0)},
            {1.0}, shear(1.0), [Dr](double) { return Dr; }, 0, t, o);
        const Matrix3 iso = planar ? Matrix3(0.5*P) : Matrix3(Matrix3::Identity()/3.0);
        const double rate = planar ? 4*Dr : 6*Dr;
        double worst = 0, meanErr = 0;
        for (std::size_t k = 0; k < t.size(); ++k)
        {
            const Matrix3 R = shearRotation(t[k]);
            Matrix3 B0 = -iso;
            B0(0, 0) += 1;
            const Matrix3 e = iso + std::exp(-rate*t[k])*R*B0*R.transpose();
            worst = std::max(worst, maxAbs(A[k] - e));
            for (int i = 0; i < 3; ++i)
            for (int j = i; j < 3; ++j)
            {
                meanErr += (A[k](i, j) - e(i, j))/18.0;
            }
            std::printf("%s t = %g: A_xx %.5f exact %.5f, A_xy %.5f exact %.5f\n",
                planar ? "2-D" : "3-D", t[k], A[k](0, 0), e(0, 0), A[k](0, 1),
                e(0, 1));
        }
        std::printf("%s: max error %.3e, mean error %.3e (sigma %.2e)\n",
            planar ? "2-D" : "3-D", worst, meanErr, sigma);
        EXPECT_LT(worst, 4*sigma + 2e-4);
        EXPECT_LT(std::abs(meanErr), 4*sigma/std::sqrt(18.0) + 2e-4);
        if (planar)
        {
            EXPECT_EQ(A.back()(2, 2), 0.0);
        }
    }
}


TEST(ClosureFree, ClosureBiasInShear)
{
    // The steady A11 (flow direction) in simple shear (gdot 1, rp 10): the
    // closures against the closure-free ensemble (isotropic start, M
    // members, h = 0.05; time mean over t in [150, 300], long against the
    // diffusion time 1/(6 C_I gdot) <= 33). The ensemble's sampling std at
    // one time is <= 0.5/sqrt(M) (M = 1500: 0.013, less in the time mean);
    // its step bias O(h D_r) ~ 5e-4. Asserted: the closures' steady A11
    // is above the closure-free one (the documented bias) by more than 4
    // std (0.052) in 3-D (both closures) and in 2-D (quadratic); the 2-D
    // hybrid's bias (measured +0.03 to +0.05 with M = 4000) is below what
    // this ensemble resolves and is only printed. Numbers: docs/model.md.
    const double lambda = shapeFactor(10.0);
    const int M = 1500;
    const double tol = 4*0.5/std::sqrt(double(M));
    std::vector<double> tMean;
    for (int k = 0; k <= 30; ++k)
    {
        tMean.push_back(150 + 5.0*k);
    }
    for (bool planar : {false, true})
    {
        const Vector3 n = planar ? ez : Vector3::Zero();
        Matrix3 A0 = Matrix3::Identity()/3.0;
        if (planar)
        {
            A0 = Matrix3::Identity()/2.0;
            A0(2, 2) = 0;
        }
        for (double CI : {0.005, 0.01})
        {
            BO::Options o;
            o.lambda = lambda;
            o.maxStep = 0.05;
            o.planeNormal = n;
            o.seed = 3;
            o.antithetic = false;   // M independent members
            const std::vector<Matrix3> Ae = BO::integrate
            (
                randomDirections(M, planar, 11), std::vector<double>(M, 1.0),
                shear(1.0), [CI](double) { return CI; }, 0, tMean, o
            );
            double a11 = 0;
            for (const Matrix3& A : Ae)
            {
                a11 += A(0, 0)/Ae.size();
            }
            const std::vector<Matrix3> Aq = integrate(A0, shear(1.0), 0, 300,
                15000, CI, lambda, Closure::quadratic, {300}, n);
            const std::vector<Matrix3> Ah = integrate(A0, shear(1.0), 0, 300,
                15000, CI, lambda, Closure::hybrid, {300}, n);
            std::printf("%s C_I = %.3f: steady A11 closure-free %.4f, "
                "quadratic %.4f (+%.4f), hybrid %.4f (+%.4f)\n",
                planar ? "2-D" : "3-D", CI, a11, Aq[0](0, 0),
                Aq[0](0, 0) - a11, Ah[0](0, 0), Ah[0](0, 0) - a11);
            EXPECT_GT(Aq[0](0, 0) - a11, tol);
            if (!planar)
            {
                EXPECT_GT(Ah[0](0, 0) - a11, tol);
            }
        }
    }
}


TEST(ClosureFree, RecoversCI)
{
    // Data: N = 100 fibers from isotropic orientations, each one member of
    // an ensemble with C_I = 0.005 (data seed j = 1..K): the "measured"
    // A_k, 20 samples on (0, 10], shear gdot 1, rp 10, 3-D and planar.
    // The model: the same 100 initial orientations, 2 antithetic pairs
    // each, seed 1000 (common random numbers: S(C_I) smooth). The data's own
    // diffusion noise makes each fit scatter; its size is measured over the
    // K = 8 data seeds (sample std sd). The fit is unbiased to first order
    // (data and model have the same law at 0.005), so the mean of the K
    // fits must lie within 4 sd/sqrt(K) of 0.005 (a 4-sigma band of the
    // mean, t with 7 degrees of freedom: p ~ 0.005), and each fit within
    // 4 sd. The scatter must be informative: sd < 0.005/2.
    const double lambda = shapeFactor(10.0);
    const int N = 100;
    const int K = 8;
    const std::vector<double> t = sampleTimes(0.5, 20);
    for (bool planar : {false, true})
    {
        const Vector3 n = planar ? ez : Vector3::Zero();
        const std::vector<Vector3> p0 = randomDirections(N, planar, 5);
        const std::vector<double> w(N, 1.0);
        BO::Options om;
        om.lambda = lambda;
        om.maxStep = 0.05;
        om.planeNormal = n;
        om.seed = 1000;
        om.replicas = 2;
        const OrientationModel m = BO::model(p0, w, shear(1.0), 0, t, om);
        std::vector<double> fits;
        int nEval = 0;
        for (int j = 1; j <= K; ++j)
        {
            BO::Options od = om;
            od.replicas = 1;
            od.antithetic = false;  // one member per fiber
            od.seed = j;
            const std::vector<Matrix3> data =
                BO::model(p0, w, shear(1.0), 0, t, od)(0.005);
            const FitResult r = fitCI(data, m, 0.05, 1e-4, 10);
            fits.push_back(r.CI);
            nEval += r.nEvaluations;
        }
        double mean = 0, sd = 0;
        for (double c : fits)
        {
            mean += c/K;
        }
        for (double c : fits)
        {
            sd += (c - mean)*(c - mean)/(K - 1);
        }
        sd = std::sqrt(sd);
        std::printf("%s closure-free, %d fits: mean CI = %.6f (error %.2e), "
            "sd %.2e, band of the mean %.2e; ||s|| = %.1f; %d integrations\n",
            planar ? "2-D" : "3-D", K, mean, mean - 0.005, sd,
            4*sd/std::sqrt(double(K)), sensitivity(m, 0.005, 1e-4), nEval);
        EXPECT_LT(std::abs(mean - 0.005), 4*sd/std::sqrt(double(K)));
        for (double c : fits)
        {
            EXPECT_LT(std::abs(c - 0.005), 4*sd);
        }
        EXPECT_LT(sd, 0.5*0.005);
    }
}


TEST(ClosureFree, SmoothAtZero)
{
    // With antithetic pairs A(C_I) is even in sqrt(C_I): A = A(0) + b C_I
    // + O(C_I^2), so the one-sided slope at 0 with steps h and h/10 agrees
    // to O(h |A''|/|b|); without pairs the mean of a finite ensemble has a
    // term ~ sqrt(C_I/M) and the slope grows as h^(-1/2) (a factor
    // sqrt(10) = 3.16 between the two steps). The Taylor range is short:
    // Jeffery's rotation near the flow direction amplifies an angle
    // perturbation, and a finite ensemble's A(C_I) bends on a scale
    // C_I ~ 1e-5 (measured: 2.6 % between the steps 1e-6 and 1e-7, so
    // |A''|/|b| ~ 3e4); at h = 1e-7 the O(h |A''|/|b|) difference is
    // ~ 3e-3, the round-off of the differences ~ 1e-10. Asserted: within
    // 1 % with pairs, more than a factor 2 apart without.
    const std::vector<double> t = sampleTimes(1.0, 10);
    const std::vector<Vector3> p0 = randomDirections(50, true, 9);
    const std::vector<double> w(50, 1.0);
    BO::Options o;
    o.lambda = shapeFactor(10.0);
    o.maxStep = 0.05;
    o.planeNormal = ez;
    o.replicas = 2;
    const double h = 1e-7;
    const OrientationModel pairs = BO::model(p0, w, shear(1.0), 0, t, o);
    const double s1 = sensitivity(pairs, 0, h), s2 = sensitivity(pairs, 0, h/10);
    o.antithetic = false;
    const OrientationModel single = BO::model(p0, w, shear(1.0), 0, t, o);
    const double u1 = sensitivity(single, 0, h), u2 = sensitivity(single, 0, h/10);
    std::printf("slope at C_I = 0, steps %g and %g: antithetic %.4f %.4f, "
        "single %.4f %.4f\n", h, h/10, s1, s2, u1, u2);
    EXPECT_NEAR(s2/s1, 1.0, 0.01);
    EXPECT_GT(u2/u1, 2.0);
}
