/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Function
    Foam::matrixViscosityAt

Description
    The matrix's dynamic viscosity [Pa s] at a uniform shear rate gdot
    [1/s], from a flow case's constant/transportProperties, for the
    contact law's default eta (docs/core-contact.md "Defaults"):
    - single phase: rho nu(gdot), rho the cloud's material density;
    - two phases (an entry "phases (p1 p2)", interFoam): the first, the
      polymer phase: rho1 nu1(gdot) from its sub-dictionary (not the
      mixture, and not the gas).
    nu(gdot) evaluates the transport model as OpenFOAM does at
    strainRate = sqrt(2) |symm(grad U)| = gdot (simple shear): Newtonian,
    BirdCarreau, CrossPowerLaw, powerLaw, HerschelBulkley. Another model
    returns -1 (the caller falls back to the flow's mean on the fibers)
    and names it in model.

SourceFiles
    matrixViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef matrixViscosity_H
#define matrixViscosity_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- eta at gdot (-1: a transport model not evaluated here); model: the
//  transport model's name (and the phase's)
scalar matrixViscosityAt
(
    const dictionary& transportProperties,
    const scalar rhoMaterial,
    const scalar gdot,
    word& model
);

} // End namespace Foam

#endif

// ************************************************************************* //
