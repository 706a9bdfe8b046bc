/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    fiberFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for fibers (chains of rigid segments joined by hinges)
    carried by a given matrix flow (one-way coupling).

    Reads the fiber cloud of the case (lagrangian/fiberCloud, e.g. from
    fiberSeed) and constant/fiberCloudProperties (material, hydrodynamics,
    flowProvider, integrator, bending: see fiberCloud.H). Each time step
    the cloud gathers its chains, solves their rates in the flow
    (fiberCore), moves the segments and writes the cloud at write times.
    The time step is the case's deltaT, or with "adjustTimeStep yes;" (and
    maxDeltaT) in system/controlDict the fibers' own: the largest rotation,
    hinge-angle change and, with contacts, displacement and contact load
    per step (fiberTimeStepControl.H, docs/model.md "Adaptive time
    stepping").

    Contact, walls, friction and breakage are sub-models of the cloud
    (fiberCloud.H). Parallel runs (decomposePar, then mpirun -np N
    fiberFoam -parallel) solve each fiber on the processor that holds it;
    a fiber on several processors, contacts and crossing planes stop with
    a message for now (docs/parallel.md).

    A start time without fibers (no lagrangian/fiberCloud, or an empty
    one) stops with a message naming fiberSeed.

    Stopping a run: SIGTERM or Ctrl-C (SIGINT) ends the step in progress,
    writes its time and ends with exit 0; so does "stopAt writeNow;" put
    into a runTimeModifiable controlDict during the run (OpenFOAM's Time:
    the next step is the last and is written; the change is seen when the
    file's time stamp is more than fileModificationSkew, 10 s, past the
    one the run started with). Either time is complete (the cloud,
    fiberCloudState and the completion marker) and a restart from it
    continues the run bit for bit (tests/cases/killRestart).

Usage
    fiberFoam [-case dir] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fiberCloud.H"
#include <charconv>
#include <csignal>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{
    //- The signal that asked the run to stop (0: none)
    volatile std::sig_atomic_t stopSignal = 0;

    //- SIGTERM, SIGINT: finish the step, write this time, end (a second
    //  one: the default action, the run dies; the last complete write
    //  stays, see fiberCloudState's marker)
    extern "C" void requestStop(int sig)
    {
        stopSignal = sig;
    }

    //- The adaptive step's log line, "deltaT = " and the value as Info<<
    //  writes it (%g at the stream's precision: std::to_chars gives the
    //  same text, C++17, at a fraction of the stream's instructions),
    //  ended by nl rather than endl: no flush, a write system call, per
    //  step. The line is what the tests and benchmarks count the steps by
    void logDeltaT(const Foam::scalar dt)
    {
        Foam::OSstream& os = Foam::Info();
        const std::ios_base::fmtflags special =
            std::ios_base::floatfield | std::ios_base::showpoint
          | std::ios_base::showpos | std::ios_base::uppercase;
        if (!(os.flags() & special))
        {
            char buf[80] = "deltaT = ";
            const std::to_chars_result r = std::to_chars
            (
                buf + 9, buf + sizeof(buf) - 2, dt,
                std::chars_format::general, os.precision()
            );
            if (r.ec == std::errc())
            {
                r.ptr[0] = '\n';
                r.ptr[1] = '\0';
                os << buf;
                return;
            }
        }
        os << "deltaT = " << dt << Foam::nl;
    }

    void catchStopSignals()
    {
        struct sigaction sa;
        sa.sa_handler = requestStop;
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = SA_RESETHAND;
        sigaction(SIGTERM, &sa, nullptr);
        sigaction(SIGINT, &sa, nullptr);
    }
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Fibers (chains of rigid segments) in a given flow."
    );
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    // No cloud: stop before reading the flow (a run of "0 fibers" would
    // write time directories of nothing)
    const word cloudName(fiberCloud::defaultName);
    const fileName cloudDir
    (
        runTime.path()/runTime.timeName()/cloud::prefix/cloudName
    );
    // (in parallel: on any processor; one may hold none)
    if (!returnReduce(isDir(cloudDir), orOp<bool>()))
    {
        FatalErrorInFunction
            << "No fibers at the start time " << runTime.timeName()
            << " of the case " << runTime.path() << ": no cloud directory "
            << cloudDir << nl
            << "    Put fibers into the case with fiberSeed"
            << " (system/fiberSeedDict), or start from a time that has them"
            << " (startFrom, startTime in system/controlDict)"
            << exit(FatalError);
    }

    fiberCloud fibers(mesh, cloudName, true, true);

    if (fibers.nFibers() == 0)
    {
        FatalErrorInFunction
            << "No fibers at the start time " << runTime.timeName()
            << " of the case " << runTime.path() << ": the cloud "
            << cloudDir << " holds no segments" << nl
            << "    Put fibers into the case with fiberSeed"
            << " (system/fiberSeedDict), or start from a time that has them"
            << " (startFrom, startTime in system/controlDict)"
            << exit(FatalError);
    }

    Info<< "fiberCloud " << fibers.name() << ": "
        << fibers.nFibers() << " fibers, "
        << returnReduce(fibers.size(), sumOp<label>()) << " segments, "
        << "total length " << fibers.totalLength() << " m" << nl << endl;

    Info<< "\nStarting time loop\n" << endl;

    // SIGTERM or Ctrl-C: the current step ends and its time is written
    // (stopAt writeNow in a runTimeModifiable controlDict: Time's own, it
    // makes the next step the last and a write time; logged below)
    // Adaptive time stepping, as OpenFOAM's solvers: adjustTimeStep and
    // maxDeltaT in system/controlDict; the limits are the fibers' own
    // (fiberTimeStepControl.H)
    const bool adjust =
        runTime.controlDict().getOrDefault<bool>("adjustTimeStep", false);
    const scalar maxDeltaT =
        runTime.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT);
    if (adjust)
    {
        fibers.adjustTimeStep();
    }

    catchStopSignals();
    bool first = true;
    while (runTime.run())
    {
        if (adjust && !first)
        {
            runTime.setDeltaT(fibers.nextDeltaT(maxDeltaT));
            logDeltaT(runTime.deltaTValue());
        }
        first = false;
        ++runTime;
        fibers.evolve();

        if (stopSignal)
        {
            Info<< "fiberFoam: signal " << int(stopSignal) << " ("
                << (stopSignal == SIGINT ? "SIGINT" : "SIGTERM")
                << "): writing time " << runTime.timeName()
                << " and stopping" << nl << endl;
            runTime.writeAndEnd();
            break;
        }
        if (runTime.stopAt() == Time::saWriteNow)
        {
            // Time's own: the last step, written (endTime is this time)
            Info<< "fiberFoam: stopAt writeNow ("
                << runTime.controlDict().name() << "): writing time "
                << runTime.timeName()
                << " and stopping" << nl << endl;
        }
        runTime.write();
    }
    fibers.writeSummary();

    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
