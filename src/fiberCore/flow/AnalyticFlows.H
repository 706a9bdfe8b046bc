/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::LinearFlow, UniformFlow, RigidRotationFlow, SimpleShearFlow,
    PlanarExtensionFlow, SqueezeFlow, CarreauViscosity

Description
    Analytic flows u(x, t) = u0 + L(t) x (docs/model.md "Hydrodynamics"),
    with Omega = curl(u)/2 (the axial vector of W = (L - L^T)/2) and
    gradU = L filled in. The viscosity is either constant (eta) or Carreau
    (BirdCarreau, exponent a = 2) from the local shear rate
    gdot = sqrt(2 D:D):
        eta = etaInf + (eta0 - etaInf) [1 + (k gdot)^2]^((n-1)/2)

    - UniformFlow:        u = U
    - RigidRotationFlow:  u = Omega x (x - x0)
    - SimpleShearFlow:    u = (gdot y, 0, 0)
    - PlanarExtensionFlow: u = (rate x, -rate y, 0)
    - SqueezeFlow (dissertation section 4.2, eqs. 39 and 40, compression
      molding): mould walls at z = +-h(t)/2 close at constant speed,
      h(t) = h0 + hdot t (hdot < 0), the charge is held in y and fills the
      mould in x. Eq. 40 (planar extension):
          u = -(hdot/h) x,  v = 0,  w = (hdot/h) z
      Eq. 39 ("pre-compression", not solenoidal, a tool to densify a
      cluster): u = 0, v = 0, w = (hdot/h) z. Selected by precompress.

Usage
    SimpleShearFlow shear(1.0, 1000.0);        // gdot [1/s], eta [Pa s]
    shear.setCarreau(CarreauViscosity{1e4, 10, 0.1, 0.4});
    FlowSample s;
    shear.sample(&x, 1, t, &s);

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_AnalyticFlows_H
#define fiberCore_AnalyticFlows_H

#include "flow/FlowField.H"

namespace fiberCore
{

//- Carreau (BirdCarreau) viscosity law, exponent a = 2
struct CarreauViscosity
{
    //- Zero-shear viscosity [Pa s]
    double eta0 = 0;

    //- Infinite-shear viscosity [Pa s]
    double etaInf = 0;

    //- Time constant k [s] (docs/model.md "Symbols that clash": never
    //  call it lambda)
    double k = 0;

    //- Power-law index n
    double n = 1;

    //- Viscosity at shear rate gdot
    double viscosity(double gdot) const;
};


//- Shear rate gdot = sqrt(2 D:D) of a velocity gradient L
double shearRate(const Matrix3& gradU);

//- Omega = curl(u)/2 from L_ij = du_i/dx_j
Vector3 rotationRate(const Matrix3& gradU);


class LinearFlow
:
    public FlowField
{
protected:

    //- Constant viscosity when no Carreau law is set
    double eta_;

    bool carreau_ = false;
    CarreauViscosity law_;

public:

    explicit LinearFlow(double eta);

    //- Switch to a Carreau viscosity from the local shear rate
    void setCarreau(const CarreauViscosity& law);

    //- Velocity gradient L(t)
    virtual Matrix3 gradU(double t) const = 0;

    //- Velocity at the origin u0(t)
    virtual Vector3 u0(double t) const;

    void sample
    (
        const Vector3* x,
        int n,
        double t,
        FlowSample* out
    ) const override;
};


class UniformFlow
:
    public LinearFlow
{
    Vector3 U_;

public:

    UniformFlow(const Vector3& U, double eta);
    Matrix3 gradU(double t) const override;
    Vector3 u0(double t) const override;
};


class RigidRotationFlow
:
    public LinearFlow
{
    Vector3 Omega_;
    Vector3 x0_;

public:

    //- Rotation with angular velocity Omega about the point x0
    RigidRotationFlow(const Vector3& Omega, double eta,
        const Vector3& x0 = Vector3::Zero());
    Matrix3 gradU(double t) const override;
    Vector3 u0(double t) const override;
};


class SimpleShearFlow
:
    public LinearFlow
{
    double gdot_;

public:

    SimpleShearFlow(double gdot, double eta);
    Matrix3 gradU(double t) const override;
};


class PlanarExtensionFlow
:
    public LinearFlow
{
    double rate_;

public:

    PlanarExtensionFlow(double rate, double eta);
    Matrix3 gradU(double t) const override;
};


class SqueezeFlow
:
    public LinearFlow
{
    double h0_;
    double hdot_;
    bool precompress_;

public:

    //- Gap h(t) = h0 + hdot t (hdot < 0 closes it); precompress: eq. 39
    SqueezeFlow(double h0, double hdot, double eta, bool precompress = false);

    //- Gap between the mould walls at time t (must stay > 0)
    double gap(double t) const;

    Matrix3 gradU(double t) const override;
};

} // End namespace fiberCore

#endif
