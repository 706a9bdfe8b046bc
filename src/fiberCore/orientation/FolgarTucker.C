/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "orientation/FolgarTucker.H"
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fiberCore
{
namespace FolgarTucker
{

double shapeFactor(double rp)
{
    const double r2 = rp*rp;
    return (r2 - 1.0)/(r2 + 1.0);
}


Matrix3 closeA4D(const Matrix3& A, const Matrix3& D, Closure closure)
{
    const double AD = A.cwiseProduct(D).sum();
    const Matrix3 quad = A*AD;
    if (closure == Closure::quadratic)
    {
        return quad;
    }

    // Linear closure contracted with D (D symmetric):
    //   d_ij d_kl D_kl + d_ik d_jl D_kl + d_il d_jk D_kl = tr(D) d_ij + 2 D_ij
    //   A_ij d_kl D_kl = A_ij tr(D),  A_kl d_ij D_kl = (A:D) d_ij,
    //   A_ik d_jl D_kl + A_il d_jk D_kl = 2 (A D)_ij,
    //   A_jl d_ik D_kl + A_jk d_il D_kl = 2 (D A)_ij
    const Matrix3 Id = Matrix3::Identity();
    const double trD = D.trace();
    const Matrix3 lin =
        -(1.0/35.0)*(trD*Id + 2.0*D)
      + (1.0/7.0)*(trD*A + 2.0*(A*D) + 2.0*(D*A) + AD*Id);

    const double f = 1.0 - 27.0*A.determinant();
    return (1.0 - f)*lin + f*quad;
}


Matrix3 closeA4DPlanar
(
    const Matrix3& A,
    const Matrix3& D,
    const Vector3& n,
    Closure closure
)
{
    const double AD = A.cwiseProduct(D).sum();
    const Matrix3 quad = A*AD;
    if (closure == Closure::quadratic)
    {
        return quad;
    }

    // The 2-D linear closure contracted with D (D symmetric, in the
    // plane), the 3-D algebra with d_ij -> P_ij (P D = D P = D):
    //   -(1/24)(tr(D) P + 2 D) + (1/6)(tr(D) A + 2 A D + 2 D A + (A:D) P)
    const Matrix3 P = Matrix3::Identity() - n*n.transpose();
    const double trD = D.trace();
    const Matrix3 lin =
        -(1.0/24.0)*(trD*P + 2.0*D)
      + (1.0/6.0)*(trD*A + 2.0*(A*D) + 2.0*(D*A) + AD*P);

    // det_2 A: product of the in-plane eigenvalues (the third is 0)
    const double trA = A.trace();
    const double det2 = 0.5*(trA*trA - (A*A).trace());
    const double f = 1.0 - 4.0*det2;
    return (1.0 - f)*lin + f*quad;
}


Matrix3 rate
(
    const Matrix3& A,
    const Matrix3& gradU,
    double CI,
    double lambda,
    Closure closure,
    const Vector3& planeNormal
)
{
    const double nn = planeNormal.squaredNorm();
    if (nn == 0)
    {
        const Matrix3 W = 0.5*(gradU - gradU.transpose());
        const Matrix3 D = 0.5*(gradU + gradU.transpose());
        const double gdot = std::sqrt(2.0*D.cwiseProduct(D).sum());

        return W*A - A*W
          + lambda*(D*A + A*D - 2.0*closeA4D(A, D, closure))
          + 2.0*CI*gdot*(Matrix3::Identity() - 3.0*A);
    }

    const Vector3 n = planeNormal/std::sqrt(nn);
    const Matrix3 P = Matrix3::Identity() - n*n.transpose();
    const Matrix3 L = P*gradU*P;
    const Matrix3 W = 0.5*(L - L.transpose());
    const Matrix3 D = 0.5*(L + L.transpose());
    const double gdot = std::sqrt(2.0*D.cwiseProduct(D).sum());

    return W*A - A*W
      + lambda*(D*A + A*D - 2.0*closeA4DPlanar(A, D, n, closure))
      + 2.0*CI*gdot*(P - 2.0*A);
}


Matrix3 rk4Step
(
    const Matrix3& A,
    const VelocityGradient& gradU,
    double t,
    double dt,
    double CI,
    double lambda,
    Closure closure,
    const Vector3& n
)
{
    const Matrix3 Lh = gradU(t + 0.5*dt);
    const Matrix3 k1 = rate(A, gradU(t), CI, lambda, closure, n);
    const Matrix3 k2 = rate(A + 0.5*dt*k1, Lh, CI, lambda, closure, n);
    const Matrix3 k3 = rate(A + 0.5*dt*k2, Lh, CI, lambda, closure, n);
    const Matrix3 k4 = rate(A + dt*k3, gradU(t + dt), CI, lambda, closure, n);
    return A + (dt/6.0)*(k1 + 2.0*k2 + 2.0*k3 + k4);
}


std::vector<Matrix3> integrate
(
    const Matrix3& A0,
    const VelocityGradient& gradU,
    double t0,
    double t1,
    int nSteps,
    double CI,
    double lambda,
    Closure closure,
    const std::vector<double>& outTimes,
    const Vector3& n
)
{
    if (nSteps < 1 || !(t1 >= t0))
    {
        throw std::invalid_argument
        (
            "FolgarTucker::integrate: need nSteps >= 1 and t1 >= t0"
        );
    }
    for (std::size_t k = 0; k < outTimes.size(); ++k)
    {
        if
        (
            outTimes[k] < t0 || outTimes[k] > t1
         || (k > 0 && outTimes[k] < outTimes[k - 1])
        )
        {
            throw std::invalid_argument
            (
                "FolgarTucker::integrate: output times must be "
                "non-decreasing and in [t0, t1]"
            );
        }
    }

    const double dt = (t1 - t0)/nSteps;
    // Output times within this of a step time are taken as that step
    const double snap = 1e-12*std::max(1.0, std::abs(t1 - t0));

    std::vector<Matrix3> out;
    out.reserve(outTimes.size());

    Matrix3 A = A0;
    int step = 0;
    double t = t0;
    std::size_t k = 0;
    while (k < outTimes.size())
    {
        const double tk = outTimes[k];
        // Advance while the next step time does not pass tk
        while (step < nSteps && t0 + (step + 1)*dt <= tk + snap)
        {
            A = rk4Step(A, gradU, t, dt, CI, lambda, closure, n);
            ++step;
            t = (step == nSteps) ? t1 : t0 + step*dt;
        }
        const double h = tk - t;
        if (std::abs(h) <= snap)
        {
            out.push_back(A);
        }
        else
        {
            out.push_back(rk4Step(A, gradU, t, h, CI, lambda, closure, n));
        }
        ++k;
    }
    return out;
}


double squaredResidual
(
    const std::vector<Matrix3>& A,
    const std::vector<Matrix3>& B
)
{
    if (A.size() != B.size())
    {
        throw std::invalid_argument
        (
            "FolgarTucker::squaredResidual: sizes differ"
        );
    }
    double S = 0;
    for (std::size_t k = 0; k < A.size(); ++k)
    {
        S += (A[k] - B[k]).squaredNorm();
    }
    return S;
}


FitResult fitCI
(
    const std::vector<double>& times,
    const std::vector<Matrix3>& Ameasured,
    const Matrix3& A0,
    const VelocityGradient& gradU,
    double t0,
    int nSteps,
    double lambda,
    Closure closure,
    double CImax,
    double relTol,
    int nScan,
    const Vector3& planeNormal
)
{
    if (times.empty() || times.size() != Ameasured.size())
    {
        throw std::invalid_argument
        (
            "FolgarTucker::fitCI: need as many measured tensors as times (> 0)"
        );
    }
    const double t1 = times.back();
    return fitCI
    (
        Ameasured,
        [&](double CI)
        {
            return integrate
            (
                A0, gradU, t0, t1, nSteps, CI, lambda, closure, times,
                planeNormal
            );
        },
        CImax, relTol, nScan
    );
}


FitResult fitCI
(
    const std::vector<Matrix3>& Ameasured,
    const OrientationModel& model,
    double CImax,
    double relTol,
    int nScan
)
{
    if (Ameasured.empty())
    {
        throw std::invalid_argument
        (
            "FolgarTucker::fitCI: need measured tensors"
        );
    }
    if (!(CImax > 0) || !(relTol > 0) || nScan < 2)
    {
        throw std::invalid_argument
        (
            "FolgarTucker::fitCI: need CImax > 0, relTol > 0, nScan >= 2"
        );
    }

    FitResult r;
    auto S = [&](double CI)
    {
        ++r.nEvaluations;
        return squaredResidual(model(CI), Ameasured);
    };

    // Coarse scan: bracket the best of nScan + 1 points
    const double h = CImax/nScan;
    int iBest = 0;
    double SBest = S(0.0);
    for (int i = 1; i <= nScan; ++i)
    {
        const double Si = S(i*h);
        if (Si < SBest)
        {
            SBest = Si;
            iBest = i;
        }
    }
    double a = std::max(0, iBest - 1)*h;
    double b = std::min(nScan, iBest + 1)*h;

    // Golden-section search on [a, b]
    const double invPhi = 0.5*(std::sqrt(5.0) - 1.0);
    double c = b - invPhi*(b - a);
    double d = a + invPhi*(b - a);
    double Sc = S(c);
    double Sd = S(d);
    const double floor = 1e-3*CImax;
    while (b - a > relTol*(std::abs(0.5*(a + b)) + floor))
    {
        if (Sc <= Sd)
        {
            b = d;
            d = c;
            Sd = Sc;
            c = b - invPhi*(b - a);
            Sc = S(c);
        }
        else
        {
            a = c;
            c = d;
            Sc = Sd;
            d = a + invPhi*(b - a);
            Sd = S(d);
        }
    }

    // Best of the final interior points and the scan's best point
    r.CI = (Sc <= Sd) ? c : d;
    r.residual = std::min(Sc, Sd);
    if (SBest < r.residual)
    {
        r.CI = iBest*h;
        r.residual = SBest;
    }
    return r;
}



double sensitivity(const OrientationModel& model, double CI, double h)
{
    const double lo = std::max(0.0, CI - h);
    const double hi = lo + 2.0*h;
    const std::vector<Matrix3> Am = model(lo);
    const std::vector<Matrix3> Ap = model(hi);
    return std::sqrt(squaredResidual(Ap, Am))/(hi - lo);
}

double noiseFloor
(
    const OrientationModel& model,
    double S0,
    double CImax,
    int nScan,
    double relTol
)
{
    const std::vector<Matrix3> A0 = model(0.0);
    const double target = 2.0*std::sqrt(std::max(S0, 0.0));
    auto departure = [&](double CI)
    {
        return std::sqrt(squaredResidual(model(CI), A0));
    };
    const double h = CImax/std::max(nScan, 1);
    double a = 0;
    double b = -1;
    for (int i = 1; i <= nScan; ++i)
    {
        if (departure(i*h) >= target)
        {
            a = (i - 1)*h;
            b = i*h;
            break;
        }
    }
    if (b < 0)
    {
        return CImax;
    }
    while (b - a > relTol*CImax)
    {
        const double c = 0.5*(a + b);
        if (departure(c) >= target)
        {
            b = c;
        }
        else
        {
            a = c;
        }
    }
    return b;
}

} // End namespace FolgarTucker
} // End namespace fiberCore
