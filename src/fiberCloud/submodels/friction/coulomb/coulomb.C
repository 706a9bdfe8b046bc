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
      ? coeffs_.getCheck<scalar>("epsV", scalarMinMax(VSMALL, GREAT)) : -1)
{
    Info<< "    coulomb: mu " << mu_;
    if (epsV_ > 0)
    {
        Info<< ", epsV " << epsV_ << " m/s";
    }
    Info<< endl;
}


// ************************************************************************* //
