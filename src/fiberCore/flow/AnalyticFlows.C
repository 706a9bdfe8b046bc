/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flow/AnalyticFlows.H"
#include <cmath>
#include <stdexcept>

namespace fiberCore
{

double CarreauViscosity::viscosity(double gdot) const
{
    const double kg = k*gdot;
    return etaInf + (eta0 - etaInf)*std::pow(1.0 + kg*kg, 0.5*(n - 1.0));
}


double shearRate(const Matrix3& gradU)
{
    const Matrix3 D = 0.5*(gradU + gradU.transpose());
    return std::sqrt(2.0*D.cwiseProduct(D).sum());
}


Vector3 rotationRate(const Matrix3& L)
{
    // curl(u)_x = du_z/dy - du_y/dz = L(2,1) - L(1,2), and cyclic
    return 0.5*Vector3(L(2, 1) - L(1, 2), L(0, 2) - L(2, 0), L(1, 0) - L(0, 1));
}


LinearFlow::LinearFlow(double eta)
:
    eta_(eta)
{}


void LinearFlow::setCarreau(const CarreauViscosity& law)
{
    carreau_ = true;
    law_ = law;
}


Vector3 LinearFlow::u0(double) const
{
    return Vector3::Zero();
}


void LinearFlow::sample
(
    const Vector3* x,
    int n,
    double t,
    FlowSample* out
) const
{
    const Matrix3 L = gradU(t);
    const Vector3 U0 = u0(t);
    const Vector3 Om = rotationRate(L);
    // Linear flow: gdot is uniform, so eta is too
    const double eta = carreau_ ? law_.viscosity(shearRate(L)) : eta_;
    for (int i = 0; i < n; ++i)
    {
        out[i].u = U0 + L*x[i];
        out[i].Omega = Om;
        out[i].eta = eta;
        out[i].gradU = L;
        out[i].hasGradU = true;
    }
}


UniformFlow::UniformFlow(const Vector3& U, double eta)
:
    LinearFlow(eta),
    U_(U)
{}

Matrix3 UniformFlow::gradU(double) const
{
    return Matrix3::Zero();
}

Vector3 UniformFlow::u0(double) const
{
    return U_;
}


RigidRotationFlow::RigidRotationFlow
(
    const Vector3& Omega,
    double eta,
    const Vector3& x0
)
:
    LinearFlow(eta),
    Omega_(Omega),
    x0_(x0)
{}

Matrix3 RigidRotationFlow::gradU(double) const
{
    // u = Omega x (x - x0): L = [Omega]_x
    Matrix3 L;
    L <<        0, -Omega_.z(),  Omega_.y(),
       Omega_.z(),           0, -Omega_.x(),
      -Omega_.y(),  Omega_.x(),           0;
    return L;
}

Vector3 RigidRotationFlow::u0(double) const
{
    return -Omega_.cross(x0_);
}


SimpleShearFlow::SimpleShearFlow(double gdot, double eta)
:
    LinearFlow(eta),
    gdot_(gdot)
{}

Matrix3 SimpleShearFlow::gradU(double) const
{
    Matrix3 L = Matrix3::Zero();
    L(0, 1) = gdot_;
    return L;
}


PlanarExtensionFlow::PlanarExtensionFlow(double rate, double eta)
:
    LinearFlow(eta),
    rate_(rate)
{}

Matrix3 PlanarExtensionFlow::gradU(double) const
{
    Matrix3 L = Matrix3::Zero();
    L(0, 0) = rate_;
    L(1, 1) = -rate_;
    return L;
}


SqueezeFlow::SqueezeFlow
(
    double h0,
    double hdot,
    double eta,
    bool precompress
)
:
    LinearFlow(eta),
    h0_(h0),
    hdot_(hdot),
    precompress_(precompress)
{
    if (h0 <= 0)
    {
        throw std::invalid_argument("SqueezeFlow: h0 must be > 0");
    }
}

double SqueezeFlow::gap(double t) const
{
    return h0_ + hdot_*t;
}

Matrix3 SqueezeFlow::gradU(double t) const
{
    const double h = gap(t);
    if (h <= 0)
    {
        throw std::domain_error("SqueezeFlow: the gap has closed");
    }
    const double r = hdot_/h;
    Matrix3 L = Matrix3::Zero();
    L(2, 2) = r;
    if (!precompress_)
    {
        L(0, 0) = -r;
    }
    return L;
}

} // End namespace fiberCore
