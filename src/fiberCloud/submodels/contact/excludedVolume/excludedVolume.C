/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "excludedVolume.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"
#include "frictionModel.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{
    defineTypeNameAndDebug(excludedVolume, 0);
    addToRunTimeSelectionTable(contactModel, excludedVolume, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::contactModels::excludedVolume::readTreatment(const dictionary& d)
{
    const word t = d.getOrDefault<word>("treatment", "explicit");
    if (t != "implicit" && t != "explicit")
    {
        FatalIOErrorInFunction(d)
            << "contact/excludedVolumeCoeffs/treatment " << t
            << ": explicit (default: the contact forces of the step's"
            << " start) or implicit (the contact stiffness does not limit"
            << " the step; docs/core-contact.md section 9)"
            << exit(FatalIOError);
    }
    return t == "implicit";
}


Foam::scalar Foam::contactModels::excludedVolume::readSkin
(
    const dictionary& d
)
{
    if (!d.found("skin"))
    {
        // The cost rule (docs/core-contact.md section 10)
        return 0;
    }
    ITstream& is = d.lookup("skin");
    const token t(is);
    if (t.isWord())
    {
        if (t.wordToken() != "auto")
        {
            FatalIOErrorInFunction(d)
                << "contact/excludedVolumeCoeffs/skin " << t.wordToken()
                << ": a length [m] or auto (the cost rule of"
                << " docs/core-contact.md section 10)" << exit(FatalIOError);
        }
        return 0;
    }
    return d.getCheck<scalar>("skin", scalarMinMax(VSMALL, GREAT));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactModels::excludedVolume::excludedVolume(const dictionary& dict, const scalar rho)
:
    contactModel(dict, typeName),
    rho_(rho),
    nu_(coeffs_.found("nu")
      ? coeffs_.getCheck<scalar>("nu", scalarMinMax(VSMALL, GREAT)) : 0),
    shearRateRef_
    (
        coeffs_.getCheck<scalar>("shearRateRef", scalarMinMax(VSMALL, GREAT))
    ),
    Aev_(coeffs_.found("Aev")
      ? coeffs_.getCheck<scalar>("Aev", scalarMinMax(VSMALL, GREAT)) : -1),
    Bev_(coeffs_.getCheckOrDefault<scalar>("Bev", 10, scalarMinMax(VSMALL, GREAT))),
    hCut_
    (
        coeffs_.getCheckOrDefault<scalar>
        (
            "cutoff", std::log(1e3)/Bev_, scalarMinMax(VSMALL, GREAT)
        )
    ),
    skin_(readSkin(coeffs_)),
    skinCostRatio_
    (
        coeffs_.getCheckOrDefault<scalar>
        (
            "skinCostRatio", 11, scalarMinMax(VSMALL, GREAT)
        )
    ),
    nExcluded_(coeffs_.found("nExcluded")
      ? coeffs_.getCheck<label>("nExcluded", labelMinMax(1, 100)) : 0),
    implicit_(readTreatment(coeffs_))
{

    Info<< "    excludedVolume: ";
    if (nu_ > 0)
    {
        Info<< "nu " << nu_ << " m^2/s (given), ";
    }
    else
    {
        Info<< "viscosity of the flow, ";
    }
    Info<< "shearRateRef " << shearRateRef_ << " 1/s, Bev " << Bev_
        << ", cutoff " << hCut_ << ", treatment "
        << (implicit_ ? "implicit" : "explicit");
    if (skin_ == 0)
    {
        Info<< ", skin auto (skinCostRatio " << skinCostRatio_ << ")";
    }
    if (Aev_ > 0)
    {
        Info<< ", Aev " << Aev_ << " N";
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::contactModels::excludedVolume::start
(
    const scalar lRef,
    const scalar etaRef,
    frictionModel& friction
)
{
    par_ = fiberCore::ContactParameters::defaults
    (
        nu_ > 0 ? rho_*nu_ : etaRef, shearRateRef_, lRef
    );
    // The force scale of the fiber length (docs/core-contact.md "Defaults")
    par_.ev = fiberCore::ExcludedVolume::defaults
    (
        nu_ > 0 ? rho_*nu_ : etaRef, shearRateRef_, LRef_ > 0 ? LRef_ : lRef
    );
    if (Aev_ > 0)
    {
        par_.ev.Aev = Aev_;
    }
    par_.implicit = implicit_;
    etaUsed_ = nu_ > 0 ? rho_*nu_ : etaRef;
    par_.ev.Bev = Bev_;
    par_.ev.hCut = hCut_;
    friction.start(shearRateRef_, lRef);
    par_.friction = friction.active() ? &friction : nullptr;
}


Foam::label Foam::contactModels::excludedVolume::addLoads
(
    const std::vector<fiberCore::Segment>& segments,
    const std::vector<fiberCore::Vector3>& v,
    const std::vector<fiberCore::Vector3>& w,
    const std::vector<fiberCore::NeighbourPair>& pairs,
    fiberCore::SegmentLoads& loads
) const
{
    largest_ = fiberCore::LargestContact();
    return fiberCore::addContactLoads
    (
        segments, v, w, pairs, par_, loads, &largest_, &activePairs_
    );
}


// ************************************************************************* //
