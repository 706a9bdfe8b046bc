/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "live.H"
#include "addToRunTimeSelectionTable.H"
#include "fvc.H"
#include "singlePhaseTransportModel.H"
#include "incompressibleTwoPhaseMixture.H"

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

void Foam::flowProviderModels::live::update() const
{
    if (timeIndex_ == mesh_.time().timeIndex() && eta_.valid())
    {
        return;
    }
    timeIndex_ = mesh_.time().timeIndex();

    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);
    // Not registered: the solver's registry keeps only its own fields
    const IOobject io
    (
        "fiberEta",
        mesh_.time().timeName(),
        mesh_,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
    const word tp("transportProperties");
    const bool isTwoPhase =
        mesh_.foundObject<incompressibleTwoPhaseMixture>(tp);
    if (isTwoPhase)
    {
        eta_.reset
        (
            new volScalarField
            (
                io,
                mesh_.lookupObject<incompressibleTwoPhaseMixture>(tp).mu()
            )
        );
    }
    else if (mesh_.foundObject<singlePhaseTransportModel>(tp))
    {
        eta_.reset
        (
            new volScalarField
            (
                io,
                rho_*mesh_.lookupObject<singlePhaseTransportModel>(tp).nu()
            )
        );
    }
    else
    {
        FatalErrorInFunction
            << "flowProvider live: the solver has no incompressible"
            << " transport model (singlePhaseTransportModel or"
            << " incompressibleTwoPhaseMixture) named " << tp
            << exit(FatalError);
    }
    IOobject ioOmega(io);
    ioOmega.rename("fiberOmega");
    Omega_.reset(new volVectorField(ioOmega, 0.5*fvc::curl(U)));
    interp_->update(U, Omega_(), eta_());
    if (!reported_)
    {
        reported_ = true;
        Info<< "flowProvider live: eta " << gMin(eta_->primitiveField())
            << " .. " << gMax(eta_->primitiveField()) << " Pa s"
            << (isTwoPhase ? " (two-phase mixture mu)" : "") << endl;
    }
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
    timeIndex_(-1),
    reported_(false)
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
    interp_ = interpolationModel::New(coeffs_);
    sampler_.reset(new flowSampler(mesh, mesh));
    Info<< "        the solver's " << UName_ << " on its mesh ("
        << mesh.nCells() << " cells)" << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::flowProviderModels::live::~live()
{
    sampler_.clear();
    interp_.clear();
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
    sampler_->sample(interp_(), nullptr, 0, x, n, out);
}


// ************************************************************************* //
