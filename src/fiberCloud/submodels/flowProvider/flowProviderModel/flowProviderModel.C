/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowProviderModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(flowProviderModel, 0);
    defineRunTimeSelectionTable(flowProviderModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowProviderModel::flowProviderModel
(
    const dictionary& dict,
    const word& type,
    const fvMesh& mesh,
    const scalar rho
)
:
    // Required: every flow provider has coefficients
    coeffs_(dict.subDict(type + "Coeffs")),
    mesh_(mesh),
    rho_(rho)
{}


// ************************************************************************* //
