/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "freeSurfaceModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::freeSurfaceModel>
Foam::freeSurfaceModel::New(const dictionary& dict)
{
    // An optional concern: no "freeSurface" sub-dictionary means "none"
    const dictionary& d = dict.subOrEmptyDict("freeSurface");
    const word type(d.getOrDefault<word>("model", "none"));

    Info<< "    freeSurface: " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            d,
            "freeSurface",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<freeSurfaceModel>(cstrIter()(d));
}

// ************************************************************************* //
