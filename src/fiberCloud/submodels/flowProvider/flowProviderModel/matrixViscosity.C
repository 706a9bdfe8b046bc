/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "matrixViscosity.H"
#include "dimensionedScalar.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::scalar coeff
(
    const Foam::dictionary& d,
    const Foam::word& name,
    const Foam::dimensionSet& dims
)
{
    // Either form: "nu 1e-3;" or "nu [0 2 -1 0 0 0 0] 1e-3;"
    return Foam::dimensionedScalar(name, dims, d).value();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::matrixViscosityAt
(
    const dictionary& transportProperties,
    const scalar rhoMaterial,
    const scalar gdot,
    word& model
)
{
    const dictionary* d = &transportProperties;
    scalar rho = rhoMaterial;
    word phase;
    if (transportProperties.found("phases"))
    {
        phase = transportProperties.get<wordList>("phases")[0];
        d = &transportProperties.subDict(phase);
        rho = coeff(*d, "rho", dimDensity);
    }
    const word type(d->get<word>("transportModel"));
    model = phase.empty() ? type : word(type + " (phase " + phase + ")");

    const scalar sr = max(gdot, VSMALL);
    scalar nu = -1;
    if (type == "Newtonian")
    {
        nu = coeff(*d, "nu", dimViscosity);
    }
    else if (type == "BirdCarreau")
    {
        const dictionary& c = d->optionalSubDict("BirdCarreauCoeffs");
        const scalar nu0 = coeff(c, "nu0", dimViscosity);
        const scalar nuInf = coeff(c, "nuInf", dimViscosity);
        const scalar k = coeff(c, "k", dimTime);
        const scalar n = coeff(c, "n", dimless);
        const scalar a = c.found("a") ? coeff(c, "a", dimless) : 2;
        nu = nuInf + (nu0 - nuInf)*pow(1 + pow(k*sr, a), (n - 1)/a);
    }
    else if (type == "CrossPowerLaw")
    {
        const dictionary& c = d->optionalSubDict("CrossPowerLawCoeffs");
        const scalar nu0 = coeff(c, "nu0", dimViscosity);
        const scalar nuInf = coeff(c, "nuInf", dimViscosity);
        const scalar m = coeff(c, "m", dimTime);
        const scalar n = coeff(c, "n", dimless);
        nu = nuInf + (nu0 - nuInf)/(1 + pow(m*sr, n));
    }
    else if (type == "powerLaw")
    {
        const dictionary& c = d->optionalSubDict("powerLawCoeffs");
        const scalar k = coeff(c, "k", dimViscosity);
        const scalar n = coeff(c, "n", dimless);
        nu = max
        (
            coeff(c, "nuMin", dimViscosity),
            min(coeff(c, "nuMax", dimViscosity), k*pow(max(sr, SMALL), n - 1))
        );
    }
    else if (type == "HerschelBulkley")
    {
        const dictionary& c = d->optionalSubDict("HerschelBulkleyCoeffs");
        const scalar k = coeff(c, "k", dimViscosity);
        const scalar n = coeff(c, "n", dimless);
        const scalar tau0 = coeff(c, "tau0", dimViscosity/dimTime);
        const scalar nu0 = coeff(c, "nu0", dimViscosity);
        nu = min(nu0, (tau0 + k*pow(sr, n))/sr);
    }
    return nu > 0 ? rho*nu : -1;
}


// ************************************************************************* //
