/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "slenderBody.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace hydrodynamicsModels
{
    defineTypeNameAndDebug(slenderBody, 0);
    addToRunTimeSelectionTable(hydrodynamicsModel, slenderBody, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hydrodynamicsModels::slenderBody::slenderBody(const dictionary& dict)
:
    hydrodynamicsModel(dict, typeName),
    // 1..4: the Gauss-Legendre rules the core tabulates
    model_
    (
        coeffs_.getCheckOrDefault<label>
        (
            "nGauss", 2, labelMinMax(1, 4)
        )
    )
{
    Info<< "        nGauss " << coeffs_.getOrDefault<label>("nGauss", 2)
        << endl;
}


// ************************************************************************* //
