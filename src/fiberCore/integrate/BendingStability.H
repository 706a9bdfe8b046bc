/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Linear stability of explicit bending (docs/model.md "Bending"; the
    derivation and closed forms in docs/model.md "Stability limits"). For a
    straight chain of N equal segments (length l, diameter d, modulus E) in
    quiescent fluid of viscosity eta, small hinge angles obey
    dtheta/dt = G theta; the columns of G are obtained from the chain solve
    itself (each hinge bent by 1e-7 rad in a plane, rate of every angle).
    Its eigenvalues are real and negative; with the fastest decay rate
    lambdaMax, explicit Euler is stable for dt < 2/lambdaMax and AB2 for
    dt < 1/lambdaMax. Written as
    dt_crit = C eta l^4/(E d^4), C depends only on the model, N and l/d
    (table in docs/core-chain.md).

Usage
    double rate = bendingMaxRate(hydro, N, l, d, E, eta);
    double dt = bendingStableDt(hydro, N, l, d, E, eta, TimeScheme::euler);

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_BendingStability_H
#define fiberCore_BendingStability_H

#include "integrate/FiberStepper.H"

namespace fiberCore
{

//- Fastest bending decay rate lambdaMax [1/s] (N >= 2)
double bendingMaxRate
(
    const HydrodynamicModel& hydro,
    int N,
    double l,
    double d,
    double E,
    double eta
);

//- Largest stable explicit time step: 2/lambdaMax (Euler), 1/lambdaMax (AB2)
double bendingStableDt
(
    const HydrodynamicModel& hydro,
    int N,
    double l,
    double d,
    double E,
    double eta,
    TimeScheme scheme
);

} // End namespace fiberCore

#endif
