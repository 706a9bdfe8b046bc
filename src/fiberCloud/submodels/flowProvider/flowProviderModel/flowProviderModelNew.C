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
    if (!dict.isDict("flowProvider"))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword flowProvider " << (dict.found("flowProvider")
                ? "is not a dictionary" : "missing") << " in " << dict.name()
            << ": the flow the fibers see, e.g." << nl
            << "    flowProvider { model frozen; frozenCoeffs { case"
            << " \"../flow\"; time latestTime; } }" << nl
            << "Valid models: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    const dictionary& d = dict.subDict("flowProvider");
    if (!d.found("model", keyType::LITERAL))
    {
        FatalIOErrorInFunction(d)
            << "Keyword model missing in " << d.name() << ": one of "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    const word type(d.get<word>("model", keyType::LITERAL));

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
