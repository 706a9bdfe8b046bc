/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberProfile

Description
    Per-phase CPU timers of fiberCloud::evolve() (switch "profile" in
    fiberCloudProperties, default off). Phases: gather (particles to the
    FiberSet), contacts (neighbour list and contact/wall loads), sample
    (the flow provider's setFiber and sample calls inside the step),
    solve (the rest of the step: hydrodynamic assembly, chain solve,
    bending, integration, checks), breakage, scatter (particles to their
    new centres: tracking, relocation, removal) and log (progress line,
    orientation records).

    The clock is the thread's CPU time (CLOCK_THREAD_CPUTIME_ID), read
    twice per phase and step (a read costs microseconds on a virtual
    machine). "sample" lies inside the step, fiber by fiber: the time
    stamp counter is read around every setFiber/sample call (4 reads of
    a few ns per fiber) and over the whole step, and sample's CPU time is
    the step's CPU time in the ratio of the two counts (preemption by
    other processes falls into either in proportion to their length, so
    the ratio is unbiased); solve is the rest of the step. Off, every
    timer is a test of one bool: nothing is read.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef fiberProfile_H
#define fiberProfile_H

#include <array>
#include <chrono>
#include <ctime>
#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class fiberProfile Declaration
\*---------------------------------------------------------------------------*/

class fiberProfile
{
public:

    enum phase
    {
        gather, contacts, sample, solve, breakage, scatter, log, nPhases
    };

    //- Phase names, in enum order
    static const char* name(const int p)
    {
        static const char* names[nPhases] =
        {
            "gather", "contacts", "sample", "solve", "breakage", "scatter",
            "log"
        };
        return names[p];
    }

    //- A cheap clock (time stamp counter; elsewhere steady_clock) for
    //  short intervals inside a phase: wall time, so only the ratio of
    //  two such sums over one phase is used
    static double ticks()
    {
#if defined(__x86_64__) || defined(__i386__)
        return double(__rdtsc());
#else
        return std::chrono::duration<double>
        (
            std::chrono::steady_clock::now().time_since_epoch()
        ).count();
#endif
    }

    //- Thread CPU time [s]
    static double cpuNow()
    {
        timespec ts;
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return ts.tv_sec + 1e-9*ts.tv_nsec;
    }


private:

    bool on_;

    //- Accumulated CPU seconds per phase
    std::array<double, nPhases> cpu_;

    //- Steps and segment-steps timed
    long steps_;
    double segmentSteps_;


public:

    fiberProfile()
    :
        on_(false),
        cpu_{},
        steps_(0),
        segmentSteps_(0)
    {}

    void enable(const bool on)
    {
        on_ = on;
    }

    bool on() const
    {
        return on_;
    }

    //- Start of a timed interval (0 when off)
    double start() const
    {
        return on_ ? cpuNow() : 0;
    }

    //- Add the CPU time since t0 (from start()) to phase p
    void stop(const phase p, const double t0)
    {
        if (on_)
        {
            cpu_[p] += cpuNow() - t0;
        }
    }

    //- Add seconds directly (a phase measured inside another)
    void add(const phase p, const double s)
    {
        cpu_[p] += s;
    }

    //- One step of n segments done
    void count(const double nSegments)
    {
        ++steps_;
        segmentSteps_ += nSegments;
    }

    double seconds(const int p) const
    {
        return cpu_[p];
    }

    double total() const
    {
        double s = 0;
        for (const double c : cpu_)
        {
            s += c;
        }
        return s;
    }

    long steps() const
    {
        return steps_;
    }

    double segmentSteps() const
    {
        return segmentSteps_;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
