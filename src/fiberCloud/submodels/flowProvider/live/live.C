/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "live.H"
#include "addToRunTimeSelectionTable.H"
#include "fvc.H"
#include "singlePhaseTransportModel.H"
#include "incompressibleTwoPhaseMixture.H"
#include "flowFieldChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{
    defineTypeNameAndDebug(live, 0);
    addToRunTimeSelectionTable(flowProviderModel, live, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::flowProviderModels::live::currentEta(const IOobject& io) const
{
    const word tp("transportProperties");
    if (mesh_.foundObject<incompressibleTwoPhaseMixture>(tp))
    {
        return tmp<volScalarField>::New
        (
            io,
            mesh_.lookupObject<incompressibleTwoPhaseMixture>(tp).mu()
        );
    }
    if (mesh_.foundObject<singlePhaseTransportModel>(tp))
    {
        return tmp<volScalarField>::New
        (
            io,
            rho_*mesh_.lookupObject<singlePhaseTransportModel>(tp).nu()
        );
    }
    FatalErrorInFunction
        << "flowProvider live: the solver has no incompressible"
        << " transport model (singlePhaseTransportModel or"
        << " incompressibleTwoPhaseMixture) named " << tp
        << exit(FatalError);
    return tmp<volScalarField>(nullptr);
}


void Foam::flowProviderModels::live::makeLevel
(
    level& lev,
    const volVectorField& U,
    const volScalarField& eta,
    const label ti
) const
{
    // Not registered: the solver's registry keeps only its own fields
    auto io = [&](const word& n)
    {
        return IOobject
        (
            n, mesh_.time().timeName(), mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
    };
    // Own copies (internal and boundary values, patch types kept; not the
    // old-time fields)
    lev.U.reset
    (
        new volVectorField
        (
            io("fiberU"), mesh_, U.dimensions(), U.primitiveField(),
            U.boundaryField()
        )
    );
    lev.Omega.reset
    (
        new volVectorField(io("fiberOmega"), 0.5*fvc::curl(lev.U()))
    );
    lev.eta.reset
    (
        new volScalarField
        (
            io("fiberEta"), mesh_, eta.dimensions(), eta.primitiveField(),
            eta.boundaryField()
        )
    );
    if (!lev.interp.valid())
    {
        lev.interp = interpolationModel::New(coeffs_);
    }
    lev.interp->update(lev.U(), lev.Omega(), lev.eta());
    lev.timeIndex = ti;
}


void Foam::flowProviderModels::live::update() const
{
    const label ti = mesh_.time().timeIndex();
    if (new_.timeIndex == ti)
    {
        return;
    }

    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);
    const IOobject io
    (
        "fiberEta", mesh_.time().timeName(), mesh_,
        IOobject::NO_READ, IOobject::NO_WRITE, false
    );
    const tmp<volScalarField> eta(currentEta(io));

    if (new_.timeIndex == ti - 1 && new_.U.valid())
    {
        // The end of the last step is the start of this one
        old_.U.swap(new_.U);
        old_.Omega.swap(new_.Omega);
        old_.eta.swap(new_.eta);
        old_.interp.swap(new_.interp);
        std::swap(old_.timeIndex, new_.timeIndex);
    }
    else
    {
        // First step (or one after a step without samples): U.oldTime()
        // and the viscosity kept from the previous time index
        const bool prev = etaPrev_.valid() && etaIndex_ == ti - 1;
        if (!prev && !reported_)
        {
            Info<< "flowProvider live: no viscosity of time index " << ti - 1
                << " kept: the old level uses the current one" << endl;
        }
        makeLevel(old_, U.oldTime(), prev ? etaPrev_() : eta(), ti - 1);
    }
    makeLevel(new_, U, eta(), ti);
    etaPrev_.clear();

    if (!reported_)
    {
        reported_ = true;
        Info<< "flowProvider live: eta " << gMin(new_.eta->primitiveField())
            << " .. " << gMax(new_.eta->primitiveField()) << " Pa s"
            << (mesh_.foundObject<incompressibleTwoPhaseMixture>
                ("transportProperties") ? " (two-phase mixture mu)" : "")
            << "; the flow is linear in time between U.oldTime() and U"
            << endl;
    }
}


void Foam::flowProviderModels::live::updateAlpha() const
{
    const label ti = mesh_.time().timeIndex();
    if (!alphaNew_.valid())
    {
        alphaOld_.reset(new matrixFractionField(mesh_, cellPoint_));
        alphaNew_.reset(new matrixFractionField(mesh_, cellPoint_));
    }
    if (alphaNew_->index() == ti)
    {
        return;
    }
    const volScalarField& alpha1 =
        mesh_.lookupObject<incompressibleTwoPhaseMixture>
        (
            "transportProperties"
        ).alpha1();
    if (alphaNew_->index() == ti - 1)
    {
        // The end of the last step is the start of this one
        alphaOld_.swap(alphaNew_);
    }
    else
    {
        alphaOld_->update(alpha1.oldTime(), ti - 1);
    }
    alphaNew_->update(alpha1, ti);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowProviderModels::live::live
(
    const dictionary& dict,
    const fvMesh& mesh,
    const scalar rho
)
:
    sampledFlowProvider(dict, typeName, mesh, rho),
    UName_(coeffs_.getOrDefault<word>("U", "U")),
    etaIndex_(-1),
    reported_(false),
    cellPoint_(true)
{
    if (!mesh.foundObject<volVectorField>(UName_))
    {
        FatalIOErrorInFunction(coeffs_)
            << "flowProvider live samples the running solver's field "
            << UName_ << " (keyword U), which this application does not"
            << " have: live is for the fiberCloud function object inside a"
            << " transient solver; with fiberFoam use frozen or timeSeries"
            << exit(FatalIOError);
    }
    // The solver's fields as it read them, before any arithmetic of ours
    // (a NaN would stop the run by SIGFPE, naming nothing)
    const volVectorField& U = mesh.lookupObject<volVectorField>(UName_);
    flowFieldChecks::checkFinite
    (
        U,
        U.objectPath(),
        "The solver's field " + UName_ + " at time " + mesh.time().timeName()
      + " is not usable (a damaged initial field, or the result of a"
        " diverged run): correct the field, or restart from another time"
    );

    // Validate the interpolation name now (the levels make their own)
    cellPoint_ = interpolationModel::New(coeffs_)->perPoint();
    sampler_.reset(new flowSampler(mesh, mesh));

    // The viscosity of the start time: the transport model keeps no old
    // time, and the first step's old level needs it
    etaPrev_.reset
    (
        currentEta
        (
            IOobject
            (
                "fiberEta0", mesh.time().timeName(), mesh,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            )
        ).ptr()
    );
    flowFieldChecks::checkFinite
    (
        etaPrev_(),
        mesh.time().path()/mesh.time().constant()/"transportProperties",
        "The viscosity of the solver's transport model at time "
      + mesh.time().timeName() + " is not finite: check the coefficients of"
        " its viscosity model (and alpha of a two-phase case)"
    );
    etaIndex_ = mesh.time().timeIndex();
    Info<< "        the solver's " << UName_ << " on its mesh ("
        << mesh.nCells() << " cells)" << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::flowProviderModels::live::~live()
{
    sampler_.clear();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::flowProviderModels::live::sample
(
    const fiberCore::Vector3* x,
    int n,
    double t,
    fiberCore::FlowSample* out
) const
{
    update();

    // Fiber time t between the step's start (old level) and end (new)
    const Time& rt = mesh_.time();
    const scalar dt = rt.deltaTValue();
    scalar w = dt > 0 ? (t - (rt.value() - dt))/dt : 1;
    // The explicit integrators sample the step start, w = 0 up to the
    // roundoff of t - dt (and of a restarted time name): the old level
    // alone, one interpolation per point as before
    if (w < 1e-6)
    {
        sampler_->sample(old_.interp(), nullptr, 0, x, n, out);
    }
    else if (w > 1 - 1e-6)
    {
        sampler_->sample(new_.interp(), nullptr, 0, x, n, out);
    }
    else
    {
        sampler_->sample(old_.interp(), &new_.interp(), w, x, n, out);
    }
}


bool Foam::flowProviderModels::live::twoPhase() const
{
    return mesh_.foundObject<incompressibleTwoPhaseMixture>
    (
        "transportProperties"
    );
}


Foam::word Foam::flowProviderModels::live::matrixFractionName() const
{
    return twoPhase()
      ? mesh_.lookupObject<incompressibleTwoPhaseMixture>
        (
            "transportProperties"
        ).alpha1().name()
      : word::null;
}


Foam::scalar Foam::flowProviderModels::live::matrixFraction
(
    const label celli
) const
{
    const incompressibleTwoPhaseMixture* mixture =
        mesh_.findObject<incompressibleTwoPhaseMixture>("transportProperties");
    return mixture ? mixture->alpha1()[celli] : 1;
}


Foam::scalar Foam::flowProviderModels::live::matrixFractionAt
(
    const point& x,
    const label celli,
    const scalar t,
    vector& gradAlpha
) const
{
    if (!twoPhase())
    {
        gradAlpha = Zero;
        return 1;
    }
    updateAlpha();

    // Fiber time t between the step's start (old level) and end (new), as
    // in sample()
    const Time& rt = mesh_.time();
    const scalar dt = rt.deltaTValue();
    const scalar w =
        dt > 0 ? min(max((t - (rt.value() - dt))/dt, 0), 1) : 1;
    vector g0, g1;
    const scalar a0 = alphaOld_->value(x, celli, g0);
    const scalar a1 = alphaNew_->value(x, celli, g1);
    gradAlpha = (1 - w)*g0 + w*g1;
    return (1 - w)*a0 + w*a1;
}


// ************************************************************************* //
