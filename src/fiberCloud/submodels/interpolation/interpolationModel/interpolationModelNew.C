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
    // Optional: the cases written before the keyword existed use cellPoint
    const word type(dict.getOrDefault<word>("interpolation", "cellPoint"));

    Info<< "        interpolation " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "interpolation",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<interpolationModel>(cstrIter()(dict));
}


// ************************************************************************* //
