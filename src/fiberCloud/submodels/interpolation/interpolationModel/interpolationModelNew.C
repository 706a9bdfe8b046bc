/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "interpolationModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::interpolationModel> Foam::interpolationModel::New
(
    const dictionary& dict
)
{
    // interpolation { model cellPoint; } like the other concerns, or the
    // form of earlier releases, interpolation cellPoint; (both optional:
    // the cases written before the keyword existed use cellPoint)
    const bool isDict = dict.isDict("interpolation");
    const dictionary& d = isDict ? dict.subDict("interpolation") : dict;
    const word key(isDict ? "model" : "interpolation");
    const word type(d.getOrDefault<word>(key, "cellPoint"));

    Info<< "        interpolation " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            d,
            "interpolation",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<interpolationModel>(cstrIter()(dict));
}


// ************************************************************************* //
