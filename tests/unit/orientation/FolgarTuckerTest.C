/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Folgar-Tucker equation and the C_I fit (docs/model.md "Folgar-Tucker
    and the C_I fit"): closure limits, trace and symmetry under RK4,
    reduction to Jeffery's equation for a single orientation, recovery of
    C_I from noise-free and noisy synthetic data, and C_I = 0 at the bound.
    Each test states where its tolerance comes from.

\*---------------------------------------------------------------------------*/

#include "orientation/FolgarTucker.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

using namespace fiberCore;
using namespace fiberCore::FolgarTucker;

namespace
{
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

    //- Jeffery rate of a single fiber: dp/dt = W p + lambda (D p - (p.D p) p)
    Vector3 jefferyRate(const Vector3& p, const Matrix3& L, double lambda)
    {
        const Matrix3 W = 0.5*(L - L.transpose());
        const Matrix3 D = 0.5*(L + L.transpose());
        const Vector3 Dp = D*p;
        return W*p + lambda*(Dp - p.dot(Dp)*p);
    }

    //- RK4 for Jeffery's equation, nSteps of dt, constant L
    Vector3 jeffery(Vector3 p, const Matrix3& L, double lambda, double dt,
        int nSteps)
    {
        for (int i = 0; i < nSteps; ++i)
        {
            const Vector3 k1 = jefferyRate(p, L, lambda);
            const Vector3 k2 = jefferyRate(p + 0.5*dt*k1, L, lambda);
            const Vector3 k3 = jefferyRate(p + 0.5*dt*k2, L, lambda);
            const Vector3 k4 = jefferyRate(p + dt*k3, L, lambda);
            p += (dt/6.0)*(k1 + 2*k2 + 2*k3 + k4);
        }
        return p;
    }

    double maxAbs(const Matrix3& M)
    {
        return M.cwiseAbs().maxCoeff();
    }
}


TEST(FolgarTucker, ClosureLimits)
{
    // Exact algebra (tolerance 1e-14, a few round-offs of O(1) numbers):
    // both closures give p p^T (p.D p) for A = p p^T (det A = 0, f = 1), and
    // the hybrid's linear part gives the isotropic A4:D = 2 D/15 at A = Id/3
    // (f = 1 - 27/27 = 0) for traceless D.
    Matrix3 L;
    L << 0.3, 1.0, -0.2,
         0.1, -0.5, 0.4,
        -0.7, 0.2, 0.2;
    const Matrix3 D = 0.5*(L + L.transpose());
    const Vector3 p = Vector3(1, 2, -0.5).normalized();
    const Matrix3 A = p*p.transpose();
    const Matrix3 exact = A*(p.dot(D*p));
    EXPECT_LT(maxAbs(closeA4D(A, D, Closure::quadratic) - exact), 1e-14);
    EXPECT_LT(maxAbs(closeA4D(A, D, Closure::hybrid) - exact), 1e-14);
    const Matrix3 iso = Matrix3::Identity()/3.0;
    EXPECT_LT(maxAbs(closeA4D(iso, D, Closure::hybrid) - (2.0/15.0)*D), 1e-14);
    EXPECT_NEAR(shapeFactor(10.0), 99.0/101.0, 1e-15);
}


TEST(FolgarTucker, TraceAndSymmetryInShear)
{
    // tr(dA/dt) = 0 for tr A = 1 (tr(A4:D) = A:D for both closures, trD = 0)
    // and dA/dt is symmetric for symmetric A, so only round-off drifts:
    // ~1e-16 per step over 4000 steps, a random walk or at worst linear
    // growth 4e-13: tolerance 1e-12.
    const double lambda = shapeFactor(10.0);
    Matrix3 A0;
    A0 << 0.5, 0.1, 0.05,
          0.1, 0.3, -0.02,
          0.05, -0.02, 0.2;
    const std::vector<double> t = sampleTimes(2.0, 20);
    for (Closure c : {Closure::quadratic, Closure::hybrid})
    {
        const std::vector<Matrix3> A =
            integrate(A0, shear(1.0), 0, 40, 4000, 0.01, lambda, c, t);
        double trErr = 0, symErr = 0;
        for (const Matrix3& Ak : A)
        {
            trErr = std::max(trErr, std::abs(Ak.trace() - 1.0));
            symErr = std::max(symErr, maxAbs(Ak - Ak.transpose()));
        }
        std::printf("closure %d: max |tr A - 1| = %.3e, max |A - A^T| = %.3e, "
            "A11(40) = %.6f\n", int(c), trErr, symErr, A.back()(0, 0));
        EXPECT_LT(trErr, 1e-12);
        EXPECT_LT(symErr, 1e-12);
    }
}


TEST(FolgarTucker, SingleFiberIsJeffery)
{
    // C_I = 0 and A = p p^T: the quadratic (and hybrid, det A = 0) closure
    // is exact for a delta distribution, and d(p p^T)/dt with Jeffery's
    // dp/dt is exactly the FT right-hand side, so the two RK4 solutions
    // differ only by their discretisation errors, each O(dt^4). Measured:
    // halving dt changes the FT result by e; the RK4 error is ~ e 16/15.
    // With dt = 1e-3 (gdot = 1, rates O(1)) over t = 20 the bound
    // t dt^4 max|y^(5)|/C ~ 1e-11: tolerance 1e-9.
    const double lambda = shapeFactor(10.0);
    const VelocityGradient L = shear(1.0);
    const std::vector<Vector3> ps =
    {
        Vector3(1, 0, 0),                          // in the shear plane
        Vector3(0.6, 0.8, 0),                      // in the shear plane
        Vector3(0.3, -0.4, 0.5).normalized()       // out of it
    };
    const std::vector<double> t = {2.5, 5, 10, 20};
    const double dt = 1e-3;
    for (const Vector3& p0 : ps)
    {
        const Matrix3 A0 = p0*p0.transpose();
        for (Closure c : {Closure::quadratic, Closure::hybrid})
        {
            const std::vector<Matrix3> A =
                integrate(A0, L, 0, 20, int(20/dt), 0, lambda, c, t);
            const std::vector<Matrix3> A2 =
                integrate(A0, L, 0, 20, int(40/dt), 0, lambda, c, t);
            for (std::size_t k = 0; k < t.size(); ++k)
            {
                const Vector3 p =
                    jeffery(p0, L(0), lambda, dt, int(std::lround(t[k]/dt)));
                const double err = maxAbs(A[k] - p*p.transpose());
                const double rk4 = maxAbs(A[k] - A2[k])*16.0/15.0;
                if (k + 1 == t.size())
                {
                    std::printf("p0 (%.2f %.2f %.2f), closure %d, t = %g: "
                        "|A - p p^T| = %.3e, RK4 error estimate %.3e\n",
                        p0(0), p0(1), p0(2), int(c), t[k], err, rk4);
                }
                EXPECT_LT(err, 1e-9);
                EXPECT_LT(rk4, 1e-9);
            }
        }
    }
}


namespace
{
    struct ShearFitCase
    {
        double lambda = shapeFactor(10.0);
        VelocityGradient L = shear(1.0);
        Matrix3 A0 = Matrix3::Identity()/3.0;
        std::vector<double> t = sampleTimes(0.5, 40);   // (0, 20]
        int nSteps = 2000;                               // dt = 0.01
        Closure closure = Closure::hybrid;

        std::vector<Matrix3> run(double CI) const
        {
            return integrate(A0, L, 0, t.back(), nSteps, CI, lambda, closure, t);
        }

        FitResult fit(const std::vector<Matrix3>& A) const
        {
            return fitCI(t, A, A0, L, 0, nSteps, lambda, closure);
        }
    };
}


TEST(FolgarTucker, RecoversCINoiseFree)
{
    // Data from the same integrator: S(C_I) = 0 exactly at 0.005, so the
    // only error is the golden-section tolerance relTol = 1e-7 relative
    // (plus the floor 1e-7 * 1e-4 absolute): tolerance 1e-6 relative. The
    // residual is then S ~ ||s||^2 dC_I^2 <= 5.2e3 (5e-9)^2 ~ 1.3e-13
    // (||s||^2 = sum_k ||dA_k/dC_I||^2 ~ 5.2e3, RecoversCIWithNoise):
    // tolerance 1e-12.
    const ShearFitCase fc;
    const double CI0 = 0.005;
    const FitResult r = fc.fit(fc.run(CI0));
    std::printf("noise-free: CI = %.10f (rel. error %.3e), residual %.3e, "
        "%d integrations\n", r.CI, std::abs(r.CI - CI0)/CI0, r.residual,
        r.nEvaluations);
    EXPECT_NEAR(r.CI, CI0, 1e-6*CI0);
    EXPECT_LT(r.residual, 1e-12);
}


TEST(FolgarTucker, RecoversCIWithNoise)
{
    // Deterministic noise N_k of amplitude 1e-3 per component, symmetric
    // and trace-free (the data stay symmetric with trace 1). Linearising
    // A_FT(C_I) = A_FT(C_I0) + (C_I - C_I0) s_k, s_k = dA_k/dC_I (central
    // finite difference here), the least-squares minimum is shifted by
    //     dC_I = sum_k <s_k, N_k> / sum_k ||s_k||^2,
    // and Cauchy-Schwarz bounds it, with no assumption on the noise, by
    //     |dC_I| <= ||N|| / ||s||    (||.||: over all k and components).
    // For uncorrelated noise of rms sigma per component the standard
    // deviation of dC_I is sigma/||s|| = sigma/(sqrt(9 n) s_rms), so a
    // 5-sigma band is 5 noise_rms/(sqrt(9 n) s_rms) (n = 40 samples).
    // Asserted: the CS bound, the 5-sigma band, and agreement with the
    // linear prediction to 1 % of it plus 1e-9 (the second-order terms are
    // ~ dC_I ||ds/dC_I||/||s|| relative, the central difference of s is
    // O(h^2) relative, the optimiser tolerance ~ 5e-10).
    const ShearFitCase fc;
    const double CI0 = 0.005;
    const double amp = 1e-3;
    std::vector<Matrix3> A = fc.run(CI0);
    std::vector<Matrix3> N(A.size());
    for (std::size_t k = 0; k < A.size(); ++k)
    {
        Matrix3 M;
        for (int i = 0; i < 3; ++i)
        {
            for (int j = i; j < 3; ++j)
            {
                M(i, j) = amp*std::sin(1.7*k + 2.3*i + 3.1*j + 0.4*i*j);
                M(j, i) = M(i, j);
            }
        }
        M -= (M.trace()/3.0)*Matrix3::Identity();
        N[k] = M;
        A[k] += M;
    }

    const double h = 1e-5;
    const std::vector<Matrix3> Ap = fc.run(CI0 + h);
    const std::vector<Matrix3> Am = fc.run(CI0 - h);
    double sN = 0, ss = 0, NN = 0;
    for (std::size_t k = 0; k < A.size(); ++k)
    {
        const Matrix3 s = (Ap[k] - Am[k])/(2*h);
        sN += s.cwiseProduct(N[k]).sum();
        ss += s.squaredNorm();
        NN += N[k].squaredNorm();
    }
    const double predicted = sN/ss;
    const double bound = std::sqrt(NN/ss);

    const FitResult r = fc.fit(A);
    const double err = r.CI - CI0;
    std::printf("noise %.0e: CI = %.8f, CI - CI0 = %.3e, linear prediction "
        "%.3e, CS bound %.3e, ||s||_rms = %.3f, noise_rms = %.3e, "
        "residual %.3e\n", amp, r.CI, err, predicted, bound,
        std::sqrt(ss/(9.0*A.size())), std::sqrt(NN/(9.0*A.size())),
        r.residual);
    const double sRms = std::sqrt(ss/(9.0*A.size()));
    const double noiseRms = std::sqrt(NN/(9.0*A.size()));
    const double band = 5*noiseRms/(std::sqrt(9.0*A.size())*sRms);
    std::printf("5-sigma band %.3e, |fit - prediction| = %.3e\n", band,
        std::abs(err - predicted));
    EXPECT_LT(std::abs(err), bound);
    EXPECT_LT(std::abs(err), band);
    EXPECT_NEAR(err, predicted, 0.01*std::abs(predicted) + 1e-9);
}


TEST(FolgarTucker, ZeroCIAtBound)
{
    // Data with C_I = 0: the minimum is at the bound. The scan's point
    // C_I = 0 has S = 0 exactly, and golden section ends within
    // relTol (|C_I| + 1e-3 CImax) ~ 1e-11 of it: tolerance 1e-9.
    const ShearFitCase fc;
    const FitResult r = fc.fit(fc.run(0.0));
    std::printf("C_I = 0 data: CI = %.3e, residual %.3e\n", r.CI, r.residual);
    EXPECT_GE(r.CI, 0.0);
    EXPECT_LT(r.CI, 1e-9);
    EXPECT_LT(r.residual, 1e-20);
}
