/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowProviderModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::flowProviderModel> Foam::flowProviderModel::New
(
    const dictionary& dict,
    const fvMesh& mesh,
    const scalar rho
)
{
    const dictionary& d = dict.subDict("flowProvider");
    const word type(d.get<word>("model"));

    Info<< "    flowProvider: " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            d,
            "flowProvider",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<flowProviderModel>(cstrIter()(d, mesh, rho));
}


// ************************************************************************* //
