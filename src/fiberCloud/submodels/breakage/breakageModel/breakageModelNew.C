/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "breakageModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::breakageModel>
Foam::breakageModel::New(const dictionary& dict)
{
    // An optional concern: no "breakage" sub-dictionary means "none"
    const dictionary& d = dict.subOrEmptyDict("breakage");
    const word type(d.getOrDefault<word>("model", "none"));

    Info<< "    breakage: " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            d,
            "breakage",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<breakageModel>(cstrIter()(d));
}

// ************************************************************************* //
