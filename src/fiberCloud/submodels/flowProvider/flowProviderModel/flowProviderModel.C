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
    coeffs_(coeffsDict(dict, type)),
    mesh_(mesh),
    rho_(rho)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::dictionary& Foam::flowProviderModel::coeffsDict
(
    const dictionary& dict,
    const word& type
)
{
    const word key(type + "Coeffs");
    if (!dict.isDict(key))
    {
        FatalIOErrorInFunction(dict)
            << "flowProvider model " << type << " needs its coefficients:"
            << " keyword " << key << (dict.found(key)
                ? " is not a dictionary" : " missing") << " in "
            << dict.name() << " (see the " << type << " flow provider's"
            << " Usage in its header, or the tutorials)"
            << exit(FatalIOError);
    }
    return dict.subDict(key);
}


// ************************************************************************* //
