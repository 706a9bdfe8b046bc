/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberCloudState.H"
#include "IOdictionary.H"
#include "cloud.H"
#include "OFstream.H"
#include "OSspecific.H"
#include <cstdio>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- Time's time-name precision (a protected static: read through a
    //  derived class, never instantiated)
    struct timePrecision : public Foam::Time
    {
        static int get()
        {
            return precision_;
        }
    };

    //- The clock as a hex float (exact; written beside the 17 digits for
    //  whoever reads the state by eye)
    std::string hexClock(const double t)
    {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%a", t);
        return buf;
    }

    //- A time with 17 significant digits (round trip), for messages
    std::string digits17(const double t)
    {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%.17g", t);
        return buf;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberCloudState::fiberCloudState
(
    const fvMesh& mesh,
    const word& cloudName
)
:
    mesh_(mesh),
    cloudName_(cloudName),
    totalSteps_(0),
    nextFiberId_(0),
    nBroken_(0),
    nRemoved_(0),
    lRef_(0),
    LRef_(0),
    etaRef_(0),
    time_(mesh.time().value()),
    lastDeltaT_(mesh.time().deltaTValue()),
    lastFiberDeltaT_(0),
    restored_(false),
    nEvolve_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberCloudState::read()
{
    IOobject io
    (
        "fiberCloudState",
        mesh_.time().timeName(),
        "uniform"/cloud::prefix/cloudName_,
        mesh_,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return;
    }
    IOdictionary state(io);
    totalSteps_ = state.get<label>("totalSteps");
    nextFiberId_ = state.get<label>("nextFiberId");
    nBroken_ = state.get<label>("nBroken");
    nRemoved_ = state.get<label>("nRemoved");
    lRef_ = state.get<scalar>("lRef");
    // (older states have none: the longest fiber of the restart)
    state.readIfPresent("LRef", LRef_);
    // (older states have none: the contact law then samples the flow again)
    state.readIfPresent("etaRef", etaRef_);
    // The clock (written by this build; older states have none)
    restored_ = state.readIfPresent("time", time_);
    state.readIfPresent("deltaT", lastDeltaT_);
    // (older states have none: the first AB2 step takes its step's length)
    state.readIfPresent("fiberDeltaT", lastFiberDeltaT_);
    Info<< "fiberCloud " << cloudName_ << ": restart state from "
        << state.objectPath() << ": step " << totalSteps_
        << ", next fiber id " << nextFiberId_;
    if (restored_)
    {
        Info<< ", clock " << hexClock(time_).c_str() << " = "
            << digits17(time_).c_str() << " s (time name "
            << mesh_.time().timeName() << ", difference "
            << time_ - mesh_.time().value() << " s)";
    }
    else
    {
        Info<< ", no clock (state of an older build): the time name's"
            << " value is used";
    }
    Info<< nl << endl;
    checkClock(mesh_.time().value(), "at the restart");
}


void Foam::fiberCloudState::write() const
{
    IOdictionary state
    (
        IOobject
        (
            "fiberCloudState",
            mesh_.time().timeName(),
            "uniform"/cloud::prefix/cloudName_,
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    state.add("totalSteps", totalSteps_);
    state.add("nextFiberId", nextFiberId_);
    state.add("nBroken", nBroken_);
    state.add("nRemoved", nRemoved_);
    state.add("lRef", lRef_);
    state.add("LRef", LRef_);
    state.add("etaRef", etaRef_);
    state.add("time", time_);
    state.add("deltaT", lastDeltaT_);
    state.add("fiberDeltaT", lastFiberDeltaT_);
    state.add("timeHex", string(hexClock(time_)));
    const unsigned prec = IOstream::defaultPrecision(17);
    state.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        mesh_.time().writeCompression(),
        true
    );
    IOstream::defaultPrecision(prec);
}


void Foam::fiberCloudState::writeMarker() const
{
    // parallel hook (fiberParallel.H): every processor directory holds
    // its state and its marker (a restart checks its own)
    const fileName dir
    (
        mesh_.time().timePath()/"uniform"/cloud::prefix/cloudName_
    );
    mkDir(dir);
    OFstream os(dir/"fiberCloudComplete");
    os  << "// fiberFoam: the cloud " << cloudName_ << " and its state at"
        << " time " << mesh_.time().timeName() << " are written completely"
        << nl << "time " << mesh_.time().timeName() << ";" << nl;
}


const Foam::fvMesh& Foam::fiberCloudState::checkComplete
(
    const fvMesh& mesh,
    const word& cloudName
)
{
    const Time& runTime = mesh.time();
    const fileName dir(runTime.timePath()/"uniform"/cloud::prefix/cloudName);
    const fileName state(dir/"fiberCloudState");
    const fileName marker(dir/"fiberCloudComplete");
    const bool hasState = isFile(state);
    const bool hasMarker = isFile(marker);
    if (hasState && hasMarker)
    {
        return mesh;
    }

    // A continuation: an earlier time holds the cloud
    word earlier;
    const scalar now = runTime.value();
    for (const instant& t : runTime.times())
    {
        if
        (
            t.value() < now - 1e-12*max(mag(now), 1)
         && isFile
            (
                runTime.path()/t.name()/cloud::prefix/cloudName/"positions"
            )
        )
        {
            earlier = t.name();
        }
    }
    if (hasState || earlier.size())
    {
        FatalErrorInFunction
            << "Cloud " << cloudName << " at time " << runTime.timeName()
            << ": the write of this time is incomplete or damaged:" << nl
            << "    " << state << (hasState ? " is there, " : " is missing, ")
            << marker << " (written after the cloud's fields and the state)"
            << (hasMarker ? " is there" : " is missing") << nl;
        if (earlier.size())
        {
            FatalError
                << "    (time " << earlier << " holds the cloud too: this"
                << " time continues a run, and a restart needs both files)"
                << nl;
        }
        FatalError
            << "    Restart from the previous complete time (startFrom"
            << " startTime; startTime <time>;) or delete the incomplete time"
            << " directory " << runTime.timePath() << exit(FatalError);
    }
    return mesh;
}


void Foam::fiberCloudState::checkClock
(
    const scalar runTimeValue,
    const char* where
) const
{
    // A time name carries Time::precision() significant digits (general
    // format): rounding up to half a unit of its last digit, and Time
    // accepts a name within min(10^-precision, 0.1 deltaT) of the value
    const scalar t = max(mag(time_), mag(runTimeValue));
    const scalar dt = mag(mesh_.time().deltaTValue());
    const int digits = timePrecision::get();
    // (plus the roundoff of the two sums of the deltaTs since)
    const scalar tol =
        0.5*pow(10.0, 1 - digits)*t + pow(10.0, -digits)
      + (16 + nEvolve_)*SMALL*(t + dt);
    if (mag(time_ - runTimeValue) > tol)
    {
        FatalErrorInFunction
            << "Cloud " << cloudName_ << ": its clock "
            << digits17(time_).c_str()
            << " s (uniform/lagrangian/" << cloudName_ << "/fiberCloudState)"
            << " and the case's time " << digits17(runTimeValue).c_str()
            << " s "
            << where << " differ by " << time_ - runTimeValue << " s, more"
            << " than the rounding of the time name (" << tol << " s)." << nl
            << "    The state belongs to another time (copied time"
            << " directory?) or the case's deltaT was changed outside"
            << " the time loop: remove fiberCloudState's entry time to"
            << " restart at the time name's value" << exit(FatalError);
    }
}


void Foam::fiberCloudState::advance(const scalar t0, const scalar dt)
{
    time_ = t0 + dt;
    if (mag(time_) < 10*SMALL*dt)
    {
        time_ = 0;
    }
    lastDeltaT_ = dt;
    ++nEvolve_;
}


// ************************************************************************* //
