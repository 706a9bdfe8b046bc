/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::FlowField

Description
    The one interface through which the core reads the matrix flow
    (docs/model.md "Hydrodynamics"): at given points and time it returns the
    velocity u, the rotation rate Omega = curl(u)/2, the dynamic viscosity
    eta and, where the flow can give it, the velocity gradient
    L_ij = du_i/dx_j (note: OpenFOAM's fvc::grad(U) is L^T).

    Analytic flows (AnalyticFlows.H) and the OpenFOAM field adaptor plug in
    identically.

Usage
    std::vector<FlowSample> s(n);
    flow.sample(points, n, t, s.data());

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_FlowField_H
#define fiberCore_FlowField_H

#include "geometry/Segment.H"

namespace fiberCore
{

struct FlowSample
{
    //- Fluid velocity [m/s]
    Vector3 u = Vector3::Zero();

    //- Rotation rate curl(u)/2 [1/s]
    Vector3 Omega = Vector3::Zero();

    //- Dynamic viscosity [Pa s]
    double eta = 0;

    //- Velocity gradient L_ij = du_i/dx_j [1/s] (valid if hasGradU)
    Matrix3 gradU = Matrix3::Zero();

    //- True when gradU was filled in
    bool hasGradU = false;
};


class FlowField
{
public:

    virtual ~FlowField() = default;

    //- Sample the flow at n points x at time t into out[0..n)
    virtual void sample
    (
        const Vector3* x,
        int n,
        double t,
        FlowSample* out
    ) const = 0;
};

} // End namespace fiberCore

#endif
