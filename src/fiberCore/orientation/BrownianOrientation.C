/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "orientation/BrownianOrientation.H"
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace fiberCore
{
namespace BrownianOrientation
{

namespace
{
    //- Standard normal deviates by Box-Muller (pairs; deterministic)
    class NormalStream
    {
        std::mt19937_64 gen_;
        double spare_ = 0;
        bool hasSpare_ = false;

    public:
        explicit NormalStream(std::uint64_t seed) : gen_(seed) {}

        double next()
        {
            if (hasSpare_)
            {
                hasSpare_ = false;
                return spare_;
            }
            // u1 in (0, 1]: 53-bit uniform, shifted off zero
            const double scale = 1.0/9007199254740992.0;
            const double u1 = (double(gen_() >> 11) + 1.0)*scale;
            const double u2 = double(gen_() >> 11)*scale;
            const double r = std::sqrt(-2.0*std::log(u1));
            const double a = 2.0*M_PI*u2;
            spare_ = r*std::sin(a);
            hasSpare_ = true;
            return r*std::cos(a);
        }
    };


    Vector3 rk4Jeffery
    (
        const Vector3& p,
        const Matrix3& L0,
        const Matrix3& Lh,
        const Matrix3& L1,
        double h,
        double lambda
    )
    {
        const Vector3 k1 = jefferyRate(p, L0, lambda);
        const Vector3 k2 = jefferyRate(p + 0.5*h*k1, Lh, lambda);
        const Vector3 k3 = jefferyRate(p + 0.5*h*k2, Lh, lambda);
        const Vector3 k4 = jefferyRate(p + h*k3, L1, lambda);
        return (p + (h/6.0)*(k1 + 2.0*k2 + 2.0*k3 + k4)).normalized();
    }


    //- Rotary diffusion of p over h with coefficient D (n: unit plane
    //  normal, or zero in 3-D)
    Vector3 diffuse
    (
        const Vector3& p,
        double D,
        double h,
        const Vector3& n,
        bool planar,
        const Vector3& xi
    )
    {
        if (planar)
        {
            // Rotation about n by sqrt(2 D h) xi: exact on the circle
            const double a = std::sqrt(2.0*D*h)*xi(0);
            const Vector3 q = n.cross(p);
            return std::cos(a)*p + std::sin(a)*q;
        }
        const Vector3 t = xi - p.dot(xi)*p;
        return (p + std::sqrt(2.0*D*h)*t).normalized();
    }


    Matrix3 secondMoment
    (
        const std::vector<Vector3>& p,
        const std::vector<double>& w,
        double wSum
    )
    {
        Matrix3 A = Matrix3::Zero();
        for (std::size_t m = 0; m < p.size(); ++m)
        {
            A.noalias() += w[m]*(p[m]*p[m].transpose());
        }
        return A/wSum;
    }
}


double shearRate(const Matrix3& gradU, const Vector3& planeNormal)
{
    Matrix3 L = gradU;
    const double nn = planeNormal.squaredNorm();
    if (nn > 0)
    {
        const Vector3 n = planeNormal/std::sqrt(nn);
        const Matrix3 P = Matrix3::Identity() - n*n.transpose();
        L = P*gradU*P;
    }
    const Matrix3 D = 0.5*(L + L.transpose());
    return std::sqrt(2.0*D.cwiseProduct(D).sum());
}


Vector3 jefferyRate(const Vector3& p, const Matrix3& L, double lambda)
{
    const Matrix3 W = 0.5*(L - L.transpose());
    const Vector3 Dp = 0.5*(L*p + L.transpose()*p);
    return W*p + lambda*(Dp - p.dot(Dp)*p);
}


std::vector<Matrix3> integrate
(
    const std::vector<Vector3>& p0,
    const std::vector<double>& w,
    const FolgarTucker::VelocityGradient& gradU,
    const Diffusivity& Dr,
    double t0,
    const std::vector<double>& outTimes,
    const Options& o
)
{
    if (p0.empty() || p0.size() != w.size() || o.replicas < 1 || !(o.maxStep > 0))
    {
        throw std::invalid_argument
        (
            "BrownianOrientation::integrate: need as many weights as"
            " orientations (> 0), replicas >= 1 and maxStep > 0"
        );
    }
    const double nn = o.planeNormal.squaredNorm();
    const bool planar = nn > 0;
    const Vector3 n = planar ? Vector3(o.planeNormal/std::sqrt(nn)) : Vector3::Zero();
    const Matrix3 P = Matrix3::Identity() - n*n.transpose();

    // Members per orientation: replicas, or replicas antithetic pairs
    const int nRep = o.antithetic ? 2*o.replicas : o.replicas;
    std::vector<Vector3> p;
    std::vector<double> wm;
    p.reserve(p0.size()*nRep);
    wm.reserve(p0.size()*nRep);
    double wSum = 0;
    for (std::size_t i = 0; i < p0.size(); ++i)
    {
        const Vector3 q = planar ? Vector3(P*p0[i]) : p0[i];
        if (!(q.norm() > 0) || !(w[i] >= 0))
        {
            throw std::invalid_argument
            (
                "BrownianOrientation::integrate: an orientation is zero"
                " (or normal to the plane) or a weight negative"
            );
        }
        for (int r = 0; r < nRep; ++r)
        {
            p.push_back(q.normalized());
            wm.push_back(w[i]/nRep);
            wSum += w[i]/nRep;
        }
    }
    if (!(wSum > 0))
    {
        throw std::invalid_argument
        (
            "BrownianOrientation::integrate: the weights sum to zero"
        );
    }

    NormalStream normal(o.seed);
    std::vector<Matrix3> out;
    out.reserve(outTimes.size());
    double t = t0;
    for (std::size_t k = 0; k < outTimes.size(); ++k)
    {
        const double tk = outTimes[k];
        if (tk < t)
        {
            throw std::invalid_argument
            (
                "BrownianOrientation::integrate: output times must be"
                " non-decreasing and >= t0"
            );
        }
        const int nSteps = int(std::ceil((tk - t)/o.maxStep - 1e-9));
        const double h = nSteps > 0 ? (tk - t)/nSteps : 0;
        for (int s = 0; s < nSteps; ++s)
        {
            const double ts = t + s*h;
            const Matrix3 L0 = P*gradU(ts)*P;
            const Matrix3 Lh = P*gradU(ts + 0.5*h)*P;
            const Matrix3 L1 = P*gradU(ts + h)*P;
            const double D = std::max(Dr(ts + 0.5*h), 0.0);
            Vector3 xi = Vector3::Zero();
            for (std::size_t m = 0; m < p.size(); ++m)
            {
                p[m] = rk4Jeffery(p[m], L0, Lh, L1, h, o.lambda);
                // The deviates are drawn even at D = 0: the same stream
                // for every D (common random numbers); the odd member of
                // an antithetic pair takes its partner's -xi
                if (!o.antithetic || m % 2 == 0)
                {
                    xi(0) = normal.next();
                    if (!planar)
                    {
                        xi(1) = normal.next();
                        xi(2) = normal.next();
                    }
                }
                else
                {
                    xi = -xi;
                }
                p[m] = diffuse(p[m], D, h, n, planar, xi);
            }
        }
        t = tk;
        out.push_back(secondMoment(p, wm, wSum));
    }
    return out;
}


FolgarTucker::OrientationModel model
(
    const std::vector<Vector3>& p0,
    const std::vector<double>& w,
    const FolgarTucker::VelocityGradient& gradU,
    double t0,
    const std::vector<double>& outTimes,
    const Options& o
)
{
    return [=](double CI)
    {
        const Vector3 n = o.planeNormal;
        return integrate
        (
            p0, w, gradU,
            [&](double t) { return CI*shearRate(gradU(t), n); },
            t0, outTimes, o
        );
    };
}

} // End namespace BrownianOrientation
} // End namespace fiberCore
