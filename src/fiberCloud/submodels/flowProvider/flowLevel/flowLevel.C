/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowLevel.H"
#include "fvc.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowLevel::flowLevel
(
    const fileName& caseDir,
    const word& UName,
    const scalar rho,
    const dictionary& coeffs
)
:
    UName_(UName),
    rho_(rho),
    twoPhase_(false)
{
    time_.reset
    (
        new Time
        (
            Time::controlDictName,
            caseDir.path(),
            caseDir.name(),
            "system",
            "constant",
            false,
            false
        )
    );
    interp_ = interpolationModel::New(coeffs);

    const IOdictionary transportDict
    (
        IOobject
        (
            "transportProperties",
            time_->constant(),
            time_(),
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    twoPhase_ = transportDict.found("phases");
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::flowLevel::~flowLevel()
{
    // The fields and the mesh before the Time they are registered with
    interp_.clear();
    eta_.clear();
    Omega_.clear();
    mixture_.clear();
    transport_.clear();
    phi_.clear();
    U_.clear();
    mesh_.clear();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::instantList Foam::flowLevel::times() const
{
    // times() includes "constant" first when it exists: only real times
    DynamicList<instant> real;
    for (const instant& i : time_->times())
    {
        if (i.name() != time_->constant())
        {
            real.append(i);
        }
    }
    return instantList(std::move(real));
}


void Foam::flowLevel::load(const instant& t)
{
    // The interpolation model holds references: rebind after the reads
    eta_.clear();
    Omega_.clear();
    mixture_.clear();
    transport_.clear();
    phi_.clear();
    U_.clear();

    time_->setTime(t, 0);
    if (!mesh_.valid())
    {
        mesh_.reset
        (
            new fvMesh
            (
                IOobject
                (
                    polyMesh::defaultRegion,
                    time_->timeName(),
                    *time_,
                    IOobject::MUST_READ
                )
            )
        );
    }
    const fvMesh& fm = mesh_();

    U_.reset
    (
        new volVectorField
        (
            IOobject
            (
                UName_,
                time_->timeName(),
                fm,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            ),
            fm
        )
    );
    phi_.reset
    (
        new surfaceScalarField
        (
            IOobject
            (
                "phi",
                time_->timeName(),
                fm,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            fvc::flux(U_())
        )
    );

    if (twoPhase_)
    {
        // interFoam's mixture: reads alpha.<phase1> of this time
        mixture_.reset(new incompressibleTwoPhaseMixture(U_(), phi_()));
        eta_.reset(new volScalarField("eta", mixture_->mu()));
    }
    else
    {
        transport_.reset(new singlePhaseTransportModel(U_(), phi_()));
        eta_.reset(new volScalarField("eta", rho_*transport_->nu()));
    }
    Omega_.reset(new volVectorField("Omega", 0.5*fvc::curl(U_())));
    interp_->update(U_(), Omega_(), eta_());
}


// ************************************************************************* //
