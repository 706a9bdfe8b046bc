/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberCloudFunctionObject.H"
#include "addToRunTimeSelectionTable.H"
#include "IOdictionary.H"
#include <cmath>
#include <cstdio>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(fiberCloudFunctionObject, 0);
    addToRunTimeSelectionTable
    (
        functionObject,
        fiberCloudFunctionObject,
        dictionary
    );
}
}


namespace
{
    //- 17 significant digits (round trip), for messages
    std::string full(const double t)
    {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%.17g", t);
        return buf;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::fiberCloudFunctionObject::checkTransient
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
) const
{
    const dictionary& ddt = mesh_.schemesDict().subDict("ddtSchemes");
    for (const word key : {"default", "ddt(U)"})
    {
        if (ddt.found(key) && word(ddt.lookup(key)[0].wordToken())
            == "steadyState")
        {
            FatalIOErrorInFunction(dict)
                << "Function object " << name << " (type fiberCloud) needs"
                << " a transient solver: ddtSchemes " << key << " of "
                << mesh_.time().caseSystem()/"fvSchemes" << " is steadyState"
                << " (application "
                << runTime.controlDict().getOrDefault<word>("application", "?")
                << ")." << nl
                << "For fibers in a steady flow, run fiberFoam in a fiber"
                << " case with flowProvider frozen on the converged result"
                << " (frozenCoeffs { case \"<this case>\"; time latestTime; })"
                << exit(FatalIOError);
        }
    }
}


void Foam::functionObjects::fiberCloudFunctionObject::checkLiveProvider
(
    const word& name,
    const word& cloudName
) const
{
    const IOdictionary props
    (
        IOobject
        (
            cloudName + "Properties",
            mesh_.time().constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    const word provider
    (
        props.subDict("flowProvider").get<word>("model")
    );
    if (provider != "live")
    {
        FatalIOErrorInFunction(props.subDict("flowProvider"))
            << "Function object " << name << " (type fiberCloud): keyword"
            << " model of flowProvider is " << provider << "; inside a"
            << " solver the fibers sample the solver's fields: use live"
            << exit(FatalIOError);
    }
}


void Foam::functionObjects::fiberCloudFunctionObject::restoreSolverTime
(
    const word& name,
    const Time& runTime
)
{
    Time& rt = const_cast<Time&>(runTime);
    const scalar dtName = cloud_->clock() - rt.value();
    rt.setTime(cloud_->clock(), rt.timeIndex());
    const bool adjust =
        rt.controlDict().getOrDefault<bool>("adjustTimeStep", false);
    if (adjust)
    {
        rt.setDeltaT(cloud_->lastDeltaT(), false);
    }
    Info<< "fiberCloud " << cloud_->name() << " (function object "
        << name << "): the solver's time set to the cloud's clock "
        << full(cloud_->clock()).c_str() << " (time name "
        << rt.timeName() << ", " << dtName << " s from its value)";
    if (adjust)
    {
        Info<< ", deltaT to " << full(cloud_->lastDeltaT()).c_str();
    }
    Info<< nl << endl;
}


void Foam::functionObjects::fiberCloudFunctionObject::warnIfNoFibers
(
    const word& name,
    const Time& runTime,
    const word& cloudName
) const
{
    if (cloud_->nFibers() == 0)
    {
        WarningInFunction
            << "Function object " << name << " (type fiberCloud): no fibers"
            << " at time " << runTime.timeName() << " (cloud "
            << runTime.path()/runTime.timeName()/cloud::prefix/cloudName
            << "): the solver runs without fibers." << nl
            << "    Put fibers into the flow case with fiberSeed"
            << " (system/fiberSeedDict), or remove the function object"
            << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::fiberCloudFunctionObject::fiberCloudFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    nSubCycles_(1),
    maxDeltaT_(GREAT)
{
    // FatalIOError, not FatalError: functionObjectList turns a FatalError
    // of a construction into a warning and runs the solver without us
    checkTransient(name, runTime, dict);

    const word cloudName
    (
        dict.getOrDefault<word>("cloud", fiberCloud::defaultName)
    );
    checkLiveProvider(name, cloudName);

    // Fiber steps per solver step: nSubCycles, or more where the solver's
    // step exceeds maxFiberDeltaT
    nSubCycles_ = dict.getCheckOrDefault<label>
    (
        "nSubCycles", 1, labelMinMax::ge(1)
    );
    maxDeltaT_ = dict.getCheckOrDefault<scalar>
    (
        "maxFiberDeltaT", GREAT, scalarMinMax(VSMALL, GREAT)
    );
    const bool restoreTime = dict.getOrDefault<bool>("restoreTime", true);

    cloud_.reset(new fiberCloud(mesh_, cloudName, true, true));

    // A restart: the solver's time is the time name read back
    // (timePrecision digits) and, with adjustTimeStep, deltaT is
    // uniform/time's (writePrecision digits); the cloud's state holds
    // both as the uninterrupted run had them. Put them back into the
    // solver's Time before its first step, so that the solver (time-
    // dependent boundary conditions, adjustable deltaT towards the write
    // times) and the fibers continue exactly as without the restart
    if (restoreTime && cloud_->restored())
    {
        restoreSolverTime(name, runTime);
    }
    warnIfNoFibers(name, runTime, cloudName);

    // Written by write(), after the step: the solver writes its time
    // before the function objects run
    cloud_->writeOpt() = IOobject::NO_WRITE;
    Info<< "fiberCloud " << cloud_->name() << " (function object " << name
        << "): " << cloud_->nFibers() << " fibers, "
        << returnReduce(cloud_->size(), sumOp<label>()) << " segments, "
        << "nSubCycles " << nSubCycles_;
    if (maxDeltaT_ < GREAT)
    {
        Info<< ", maxFiberDeltaT " << maxDeltaT_;
    }
    Info<< nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::fiberCloudFunctionObject::execute()
{
    // deltaT/N <= maxFiberDeltaT (a relative margin against roundoff
    // adding a sub-step when deltaT is a multiple of maxFiberDeltaT)
    label n = nSubCycles_;
    const scalar dt = time_.deltaTValue();
    if (maxDeltaT_ < GREAT && dt > maxDeltaT_*n*(1 + 1e-12))
    {
        n = label(std::ceil(dt/maxDeltaT_*(1 - 1e-12)));
    }
    cloud_->evolve(n);
    return true;
}


bool Foam::functionObjects::fiberCloudFunctionObject::write()
{
    if (time_.writeTime())
    {
        cloud_->regIOobject::write();
    }
    return true;
}


// ************************************************************************* //
