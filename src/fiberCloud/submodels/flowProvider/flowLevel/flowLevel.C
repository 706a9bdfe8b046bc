/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowLevel.H"
#include "fvc.H"
#include "IOdictionary.H"
#include "flowFieldChecks.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The process-wide settings a Time sets from its controlDict: the write
//  precision of every stream and the time-name format and precision. A
//  flow case's Time must not change the fiber case's (pitzDaily's
//  writePrecision 6 wrote the fiber clouds to 6 digits: chains open by
//  1e-7 m, lengths off by 3e-8). Kept at construction, restored by restore().
class timeGlobals
:
    public Foam::Time
{
public:

    struct saved
    {
        unsigned writePrecision;
        Foam::Time::fmtflags format;
        int precision;
    };

    static saved keep()
    {
        return {Foam::IOstream::defaultPrecision(), format_, precision_};
    }

    static void restore(const saved& s)
    {
        Foam::IOstream::defaultPrecision(s.writePrecision);
        Foam::Sout.precision(s.writePrecision);
        Foam::Serr.precision(s.writePrecision);
        Foam::Pout.precision(s.writePrecision);
        Foam::Perr.precision(s.writePrecision);
        Foam::FatalError().precision(s.writePrecision);
        Foam::FatalIOError.error::operator()().precision(s.writePrecision);
        format_ = s.format;
        precision_ = s.precision;
    }
};

}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::flowLevel::readMesh()
{
    const word inst
    (
        time_->findInstance
        (
            polyMesh::meshSubDir, "points", IOobject::READ_IF_PRESENT
        )
    );
    const fileName points(time_->path()/inst/polyMesh::meshSubDir/"points");
    if (!isFile(points))
    {
        FatalIOErrorInFunction(coeffs_)
            << "The flow case " << time_->path() << " (keyword case) has"
            << " no mesh: no " << polyMesh::meshSubDir/"points" << " in"
            << " constant or in time " << time_->timeName() << nl
            << "Mesh it (blockMesh, snappyHexMesh, ...), or name the case"
            << " the flow was solved in" << exit(FatalIOError);
    }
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


void Foam::flowLevel::readVelocity()
{
    const fvMesh& fm = mesh_();

    IOobject Uio
    (
        UName_,
        time_->timeName(),
        fm,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
    if (!Uio.typeHeaderOk<volVectorField>(true))
    {
        FatalIOErrorInFunction(coeffs_)
            << "The flow case " << time_->path() << " has no velocity field "
            << UName_ << " (keyword U, default U) at time "
            << time_->timeName() << ": no file " << Uio.objectPath() << nl
            << "Its files there: ";
        const wordList names(fieldNames());
        for (const word& n : names)
        {
            FatalIOError << n << ' ';
        }
        FatalIOError
            << (names.empty() ? "none" : "") << nl
            << "Name the velocity field with keyword U, or read another"
            << " time of the flow case" << exit(FatalIOError);
    }
    U_.reset(new volVectorField(Uio, fm));
}


void Foam::flowLevel::checkInputFields() const
{
    const fvMesh& fm = mesh_();

    // Before any arithmetic on them (a NaN would stop the run by SIGFPE)
    const string hint
    (
        "The flow case's result at time " + time_->timeName() + " is not"
        " usable (a diverged or damaged run?): rerun the flow case, or"
        " read another of its times (frozen: keyword time)"
    );
    flowFieldChecks::checkFinite(U_(), U_->objectPath(), hint);
    if (twoPhase_)
    {
        // The mixture reads it (and clips it to [0, 1] at once): checked
        // first from an unregistered copy
        IOobject aio
        (
            alpha1Name_,
            time_->timeName(),
            fm,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        if (aio.typeHeaderOk<volScalarField>(true))
        {
            const volScalarField alpha1(aio, fm);
            flowFieldChecks::checkFinite(alpha1, aio.objectPath(), hint);
        }
    }
}


void Foam::flowLevel::deriveFields()
{
    const fvMesh& fm = mesh_();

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
    flowFieldChecks::checkFinite
    (
        eta_(),
        time_->path()/time_->constant()/"transportProperties",
        "The viscosity eta of the flow case at time " + time_->timeName()
      + " (from the viscosity model of its transportProperties"
      + (twoPhase_ ? string(" and " + alpha1Name_) : string())
      + ") is not finite: check the model's coefficients"
    );
    Omega_.reset(new volVectorField("Omega", 0.5*fvc::curl(U_())));
    interp_->update(U_(), Omega_(), eta_());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowLevel::flowLevel
(
    const fileName& caseDir,
    const word& UName,
    const scalar rho,
    const dictionary& coeffs,
    const word& part
)
:
    UName_(UName),
    rho_(rho),
    coeffs_(coeffs),
    twoPhase_(false)
{
    const timeGlobals::saved fiberCaseSettings = timeGlobals::keep();
    time_.reset
    (
        new Time
        (
            Time::controlDictName,
            caseDir.path(),
            // (a processorN case name: a processor case, whose system and
            // constant dictionaries are the parent case's)
            part.empty() ? fileName(caseDir.name()) : caseDir.name()/part,
            "system",
            "constant",
            false,
            false
        )
    );
    timeGlobals::restore(fiberCaseSettings);
    interp_ = interpolationModel::New(coeffs);

    IOobject transportIO
    (
        "transportProperties",
        time_->constant(),
        time_(),
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!transportIO.typeHeaderOk<IOdictionary>(false))
    {
        FatalIOErrorInFunction(coeffs)
            << "The flow case " << caseDir << " (keyword case) has no "
            << transportIO.objectPath() << ": the viscosity is read from it"
            << " (single phase: transportModel and its coefficients, as"
            << " simpleFoam and pimpleFoam read it; interFoam: phases and"
            << " their models)." << nl
            << "Name the case the flow was solved in" << exit(FatalIOError);
    }
    const IOdictionary transportDict(transportIO);
    transportDict_ = transportDict;
    twoPhase_ = transportDict.found("phases");
    if (twoPhase_)
    {
        const wordList phases(transportDict.get<wordList>("phases"));
        if (phases.size() != 2)
        {
            FatalIOErrorInFunction(transportDict)
                << "Keyword phases of the flow case's " << transportDict.name()
                << " lists " << phases.size() << " phases " << phases
                << ": a two-phase (interFoam) case names two, e.g."
                << " phases (water air);" << exit(FatalIOError);
        }
        alpha1Name_ = "alpha." + phases[0];
    }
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


Foam::wordList Foam::flowLevel::fieldNames() const
{
    // The files of the current time directory
    const fileNameList files
    (
        readDir(time_->path()/time_->timeName(), fileName::FILE)
    );
    wordList names(files.size());
    forAll(files, i)
    {
        names[i] = files[i].name();
    }
    Foam::sort(names);
    return names;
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
        readMesh();
    }
    readVelocity();
    checkInputFields();
    deriveFields();
}


// ************************************************************************* //
