/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "frictionModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::frictionModel>
Foam::frictionModel::New(const dictionary& dict)
{
    // An optional concern: no "friction" sub-dictionary means "none"
    const dictionary& d = dict.subOrEmptyDict("friction");
    const word type(d.getOrDefault<word>("model", "none"));

    Info<< "    friction: " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            d,
            "friction",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<frictionModel>(cstrIter()(d));
}

// ************************************************************************* //
