/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wallModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::wallModel>
Foam::wallModel::New(const dictionary& dict, const polyMesh& mesh)
{
    // An optional concern: no "wall" sub-dictionary means "none"
    const dictionary& d = dict.subOrEmptyDict("wall");
    const word type(d.getOrDefault<word>("model", "none"));

    Info<< "    wall: " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            d,
            "wall",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<wallModel>(cstrIter()(d, mesh));
}

// ************************************************************************* //
