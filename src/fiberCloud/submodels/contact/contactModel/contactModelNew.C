/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "contactModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::contactModel>
Foam::contactModel::New(const dictionary& dict, const scalar rho)
{
    // An optional concern: no "contact" sub-dictionary means "none"
    const dictionary& d = dict.subOrEmptyDict("contact");
    const word type(d.getOrDefault<word>("model", "none"));

    Info<< "    contact: " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            d,
            "contact",
            type,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<contactModel>(cstrIter()(d, rho));
}

// ************************************************************************* //
