/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hydrodynamicsModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::hydrodynamicsModel>
Foam::hydrodynamicsModel::New(const dictionary& dict)
{
    const dictionary& d = dict.subDict("hydrodynamics");
    const word type(d.get<word>("model"));

    Info<< "    hydrodynamics: " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            d,
            "hydrodynamics",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<hydrodynamicsModel>(cstrIter()(d));
}


// ************************************************************************* //
