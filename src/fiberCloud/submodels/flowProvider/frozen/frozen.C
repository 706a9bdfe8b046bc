/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "frozen.H"
#include "addToRunTimeSelectionTable.H"
#include "fvc.H"
#include "OSspecific.H"
#include "periodicShifts.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{
    defineTypeNameAndDebug(frozen, 0);
    addToRunTimeSelectionTable(flowProviderModel, frozen, dictionary);
}
}


namespace
{
    fiberCore::Vector3 toEigen(const Foam::vector& v)
    {
        return fiberCore::Vector3(v.x(), v.y(), v.z());
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::flowProviderModels::frozen::setFlowTime()
{
    const instantList times(time_->times());
    // times() includes "constant" first when it exists: only real times
    DynamicList<instant> real;
    for (const instant& i : times)
    {
        if (i.name() != time_->constant())
        {
            real.append(i);
        }
    }
    if (real.empty())
    {
        FatalIOErrorInFunction(coeffs_)
            << "The flow case " << caseDir_ << " has no time directories"
            << " (keyword case)" << exit(FatalIOError);
    }

    ITstream& is = coeffs_.lookup("time");
    const token tok(is);
    label index = -1;
    if (tok.isWord() && tok.wordToken() == "latestTime")
    {
        index = real.size() - 1;
    }
    else if (tok.isNumber())
    {
        const scalar value = tok.number();
        forAll(real, i)
        {
            // Time names carry timePrecision digits: match relatively
            if (mag(real[i].value() - value) <= 1e-8*max(mag(value), 1))
            {
                index = i;
            }
        }
        if (index < 0)
        {
            FatalIOErrorInFunction(coeffs_)
                << "Time " << value << " (keyword time) is not a time of"
                << " the flow case " << caseDir_ << nl
                << "Its times: " << real << exit(FatalIOError);
        }
    }
    else
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword time: expected latestTime or a time value, found "
            << tok.info() << exit(FatalIOError);
    }
    time_->setTime(real[index], 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowProviderModels::frozen::frozen
(
    const dictionary& dict,
    const fvMesh& mesh,
    const scalar rho
)
:
    flowProviderModel(dict, typeName, mesh, rho),
    caseDir_(coeffs_.get<fileName>("case")),
    sameMesh_(false),
    seed_(-1),
    nOutside_(0)
{
    caseDir_.expand();
    if (!caseDir_.isAbsolute())
    {
        caseDir_ = mesh.time().globalPath()/caseDir_;
    }
    caseDir_.clean();
    if (!isFile(caseDir_/"system"/"controlDict"))
    {
        FatalIOErrorInFunction(coeffs_)
            << "The flow case " << caseDir_ << " (keyword case) has no"
            << " system/controlDict" << exit(FatalIOError);
    }

    // The flow case's own Time: no function objects, no libraries
    time_.reset
    (
        new Time
        (
            Time::controlDictName,
            caseDir_.path(),
            caseDir_.name(),
            "system",
            "constant",
            false,
            false
        )
    );
    setFlowTime();
    const word UName(coeffs_.getOrDefault<word>("U", "U"));
    Info<< "        case " << caseDir_ << ", time " << time_->timeName()
        << ", field " << UName << endl;

    flowMesh_.reset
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
    const fvMesh& fm = flowMesh_();

    U_.reset
    (
        new volVectorField
        (
            IOobject
            (
                UName,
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

    // The flow case's constant/transportProperties (viscosity model on the
    // read U: nu is evaluated once at construction)
    transport_.reset(new singlePhaseTransportModel(U_(), phi_()));

    eta_.reset(new volScalarField("eta", rho_*transport_->nu()));
    Omega_.reset(new volVectorField("Omega", 0.5*fvc::curl(U_())));

    UInterp_.reset(new interpolationCellPoint<vector>(U_()));
    OmegaInterp_.reset(new interpolationCellPoint<vector>(Omega_()));
    etaInterp_.reset(new interpolationCellPoint<scalar>(eta_()));
    search_.reset(new meshSearch(fm));
    shifts_ = periodicShifts(fm);

    // The segment cells can seed the walk only on the same cells
    sameMesh_ = fm.nCells() == mesh.nCells();
    if (sameMesh_)
    {
        const scalar tol = 1e-9*mag(fm.bounds().span());
        sameMesh_ =
            max(mag(fm.cellCentres() - mesh.cellCentres())) <= tol;
    }
    Info<< "        flow mesh " << fm.nCells() << " cells, "
        << (sameMesh_ ? "the fiber case's mesh" : "not the fiber case's mesh"
            " (octree search)")
        << "; eta " << gMin(eta_->primitiveField()) << " .. "
        << gMax(eta_->primitiveField()) << " Pa s" << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::flowProviderModels::frozen::~frozen()
{
    // The fields and the mesh before the Time they are registered with
    search_.clear();
    etaInterp_.clear();
    OmegaInterp_.clear();
    UInterp_.clear();
    eta_.clear();
    Omega_.clear();
    transport_.clear();
    phi_.clear();
    U_.clear();
    flowMesh_.clear();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::flowProviderModels::frozen::sample
(
    const fiberCore::Vector3* x,
    int n,
    double t,
    fiberCore::FlowSample* out
) const
{
    label hint = seed_;
    for (int q = 0; q < n; ++q)
    {
        const point pt(x[q].x(), x[q].y(), x[q].z());

        point at = pt;
        label celli = -1;
        if (hint >= 0)
        {
            celli = search_->findCell(pt, hint);
        }
        if (celli < 0)
        {
            celli = search_->findCell(pt, -1);
        }
        for (const vector& shift : shifts_)
        {
            if (celli >= 0)
            {
                break;
            }
            at = pt + shift;
            celli = search_->findCell(at, -1);
        }

        fiberCore::FlowSample& s = out[q];
        s.hasGradU = false;
        if (celli < 0)
        {
            // Outside the domain: nearest cell centre value
            ++nOutside_;
            const label nearest = search_->findNearestCell(pt, -1);
            s.u = toEigen(U_()[nearest]);
            s.Omega = toEigen(Omega_()[nearest]);
            s.eta = eta_()[nearest];
            continue;
        }

        const cellPointWeight cpw(flowMesh_(), at, celli);
        s.u = toEigen(UInterp_->interpolate(cpw));
        s.Omega = toEigen(OmegaInterp_->interpolate(cpw));
        s.eta = etaInterp_->interpolate(cpw);
        hint = celli;
    }
}


// ************************************************************************* //
