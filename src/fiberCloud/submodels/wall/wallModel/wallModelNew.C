/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wallModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::wallModel>
Foam::wallModel::New(const dictionary& dict, const polyMesh& mesh)
{
    // An optional concern: no "wall" sub-dictionary means "none"; one
    // without a model is a mistake (wall { wallPatchesCoeffs { ... } }
    // would silently run without walls)
    if (dict.found("wall", keyType::LITERAL) && !dict.isDict("wall"))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword wall in " << dict.name() << " is not a dictionary:"
            << " wall { model <name>; }, the models "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    const dictionary& d = dict.subOrEmptyDict("wall");
    if (dict.found("wall", keyType::LITERAL) && !d.found("model"))
    {
        FatalIOErrorInFunction(d)
            << "Keyword model missing in " << d.name() << ": one of "
            << dictionaryConstructorTablePtr_->sortedToc()
            << " (or remove the wall dictionary: no walls)"
            << exit(FatalIOError);
    }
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
