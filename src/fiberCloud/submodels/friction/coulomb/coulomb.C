/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "coulomb.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionModels
{
    defineTypeNameAndDebug(coulomb, 0);
    addToRunTimeSelectionTable(frictionModel, coulomb, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionModels::coulomb::coulomb(const dictionary& dict)
:
    frictionModel(dict, typeName),
    mu_(coeffs_.getCheck<scalar>("mu", scalarMinMax::ge(0))),
    epsV_(coeffs_.found("epsV")
      ? coeffs_.getCheck<scalar>("epsV", scalarMinMax(VSMALL, GREAT)) : -1),
    epsVUsed_(epsV_)
{
    Info<< "    coulomb: mu " << mu_;
    if (epsV_ > 0)
    {
        Info<< ", epsV " << epsV_ << " m/s";
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::frictionModels::coulomb::start
(
    const scalar shearRateRef,
    const scalar lRef
)
{
    epsVUsed_ = epsV_ > 0 ? epsV_ : 0.1*shearRateRef*lRef;
    Info<< "fiberCloud: friction coulomb, mu " << mu_ << ", epsV "
        << epsVUsed_ << " m/s" << (epsV_ > 0 ? "" : " (0.1 shearRateRef lRef)")
        << endl;
}


// ************************************************************************* //
