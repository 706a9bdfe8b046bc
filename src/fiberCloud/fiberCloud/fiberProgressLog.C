/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberProgressLog.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberProgressLog::fiberProgressLog
(
    const word& cloudName,
    const label interval
)
:
    cloudName_(cloudName),
    interval_(interval),
    last_(std::chrono::steady_clock::now())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberProgressLog::write(const Time& runTime, const counts& c)
{
    const auto now = std::chrono::steady_clock::now();
    const scalar wall =
        std::chrono::duration<double>(now - last_).count()/interval_;
    last_ = now;
    const scalar dt = runTime.deltaTValue();
    const scalar left =
        wall*max(0, runTime.endTime().value() - runTime.value())/dt;
    Info<< "fiberCloud " << cloudName_ << ": time " << runTime.timeName()
        << ", fibers " << c.nFibers
        << ", segments " << c.nSegments
        << ", contacts " << c.nContacts << " (segment pairs in the cut-off, "
        << c.nFiberContacts << " fiber pairs)";
    if (c.nWallContacts >= 0)
    {
        Info<< " (+ " << c.nWallContacts << " wall)";
    }
    if (c.nListBuilds >= 0)
    {
        Info<< " (neighbour-list builds " << c.nListBuilds << ")";
    }
    Info<< ", broken hinges " << c.nBroken
        << ", max hinge angle " << c.maxHingeAngle << " rad"
        << ", wall time per step " << wall << " s ("
        << (wall > 0 ? c.nSubCycles*c.nSegments/wall : 0)
        << " segment-steps/s)";
    if (c.nSubCycles > 1)
    {
        Info<< " in " << c.nSubCycles << " sub-cycles";
    }
    Info<< ", estimated time left " << left << " s";
    if (c.nRemoved)
    {
        Info<< ", fibers left through outlets " << c.nRemoved;
    }
    if (c.nEverParked)
    {
        Info<< ", fibers parked beyond non-outlet boundaries " << c.nParked
            << " (" << c.nEverParked << " in this run)";
    }
    if (c.nOutside)
    {
        Info<< ", flow samples outside the domain so far " << c.nOutside;
    }
    Info<< endl;
}


void Foam::fiberProgressLog::write(const fiberProfile& profile) const
{
    // Since the first step, CPU seconds per step (log: of the steps before
    // this one's line)
    const double n = profile.steps();
    Info<< "fiberCloud " << cloudName_ << ": profile over "
        << profile.steps() << " steps, CPU s per step:";
    for (int p = 0; p < fiberProfile::nPhases; ++p)
    {
        Info<< ' ' << fiberProfile::name(p) << ' ' << profile.seconds(p)/n;
    }
    Info<< ", total " << profile.total()/n << "; "
        << profile.segmentSteps()/max(profile.total(), VSMALL)
        << " segment-steps per CPU-s" << endl;
}


// ************************************************************************* //
