/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberCloudState

Description
    The cloud's clock and the counters a restart needs, read from and
    written to uniform/lagrangian/<cloud>/fiberCloudState: totalSteps,
    nextFiberId, nBroken, nRemoved, lRef, and the clock time and deltaT
    with 17 digits (and the clock as a hex float, for the eye).

    The clock is the time the fibers are at, advanced by the case's deltaT
    as Time::operator++ advances its value: after a restart runTime.value()
    is the time name read back (timePrecision digits), while the clock is
    the exact sum of the deltaTs of the uninterrupted run, so a restart
    continues bit for bit. A clock that disagrees with the case's time by
    more than the time name's rounding stops the run.

    Data safety: after the cloud's fields and the state of a time, the
    cloud writes the marker uniform/lagrangian/<cloud>/fiberCloudComplete;
    a run that starts from a time whose state lacks the marker (a write
    killed midway), or from a continuation time (an earlier time holds the
    cloud) without the state or the marker, stops with the time, the files
    and the hint to restart from the previous time or delete this one.

SourceFiles
    fiberCloudState.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCloudState_H
#define fiberCloudState_H

#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class fiberCloudState Declaration
\*---------------------------------------------------------------------------*/

class fiberCloudState
{
    // Private data

        const fvMesh& mesh_;

        //- The cloud's name
        const word cloudName_;

        //- Steps since the start of the simulation (breakage phase)
        label totalSteps_;

        //- Next unused fiber id
        label nextFiberId_;

        //- Hinges broken and fibers removed at outlets so far
        label nBroken_;
        label nRemoved_;

        //- Reference segment length of the contact defaults [m] (0: not
        //  yet set)
        scalar lRef_;

        //- Reference fiber length of the contact force scale [m] (0: not
        //  yet set)
        scalar LRef_;

        //- Reference dynamic viscosity of the contact defaults [Pa s]: the
        //  flow's on the fibers at the first start (0: not yet set)
        scalar etaRef_;

        //- The clock [s] and the case's deltaT of the last step [s]
        scalar time_;
        scalar lastDeltaT_;

        //- The last fiber step [s] (a sub-cycle's; 0: unknown): the step of
        //  the AB2 history, for the variable-step coefficients
        scalar lastFiberDeltaT_;

        //- The clock and deltaT came from fiberCloudState
        bool restored_;

        //- evolve() calls in this run (the roundoff allowance of the clock)
        label nEvolve_;


public:

    // Constructors

        //- Construct at the case's current time
        fiberCloudState(const fvMesh& mesh, const word& cloudName);


    // Member Functions

        //- Read the state of the current time, if it has one
        void read();

        //- Write it to the current time (17 digits)
        void write() const;

        //- Write the completion marker of the current time,
        //  uniform/lagrangian/<cloud>/fiberCloudComplete (after the
        //  cloud's fields and the state: a time without it is incomplete)
        void writeMarker() const;

        //- Before the cloud of the current time is read for a run: stop,
        //  naming the time and the files, when the time's write is
        //  incomplete (a state without the marker), or when the time is a
        //  continuation (an earlier time holds the cloud) without the
        //  state or the marker. Returns mesh.
        static const fvMesh& checkComplete
        (
            const fvMesh& mesh,
            const word& cloudName
        );

        //- Stop if the clock and runTimeValue disagree beyond the rounding
        //  of the time name (where: what was compared)
        void checkClock(const scalar runTimeValue, const char* where) const;

        //- The clock after a case step from t0 by dt, as Time::operator++
        //  advances its value (reset to 0 next to 0)
        void advance(const scalar t0, const scalar dt);


        // Access

            label& totalSteps()
            {
                return totalSteps_;
            }

            label& nextFiberId()
            {
                return nextFiberId_;
            }

            label& nBroken()
            {
                return nBroken_;
            }

            label& nRemoved()
            {
                return nRemoved_;
            }

            scalar& lRef()
            {
                return lRef_;
            }

            scalar& LRef()
            {
                return LRef_;
            }

            scalar& etaRef()
            {
                return etaRef_;
            }

            scalar time() const
            {
                return time_;
            }

            scalar lastDeltaT() const
            {
                return lastDeltaT_;
            }

            scalar& lastFiberDeltaT()
            {
                return lastFiberDeltaT_;
            }

            bool restored() const
            {
                return restored_;
            }

            label nEvolve() const
            {
                return nEvolve_;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
