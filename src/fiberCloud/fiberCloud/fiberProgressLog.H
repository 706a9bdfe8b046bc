/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberProgressLog

Description
    The cloud's progress line every logInterval case steps: time, fibers,
    segments, contacts (and neighbour-list builds so far), broken hinges,
    max hinge angle, wall time per step (and segment-steps/s), estimated
    time left, fibers left through outlets, fibers parked beyond
    boundaries that are no outlets (now and in this run), flow samples
    outside; with the
    profile on, a second line with the CPU seconds per step of each phase.

SourceFiles
    fiberProgressLog.C

\*---------------------------------------------------------------------------*/

#ifndef fiberProgressLog_H
#define fiberProgressLog_H

#include "Time.H"
#include "fiberProfile.H"
#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class fiberProgressLog Declaration
\*---------------------------------------------------------------------------*/

class fiberProgressLog
{
public:

    //- What a line reports
    struct counts
    {
        label nFibers = 0;
        label nSegments = 0;
        label nContacts = 0;            //!< segment pairs in the cut-off
        label nFiberContacts = 0;       //!< fiber pairs they join
        label nWallContacts = -1;       //!< -1: no wall model
        label nListBuilds = -1;         //!< -1: no neighbour list
        label nBroken = 0;
        scalar maxHingeAngle = 0;
        label nSubCycles = 1;
        label nRemoved = 0;
        label nOutside = 0;
        label nParked = 0;              //!< fibers parked beyond walls now
        label nEverParked = 0;          //!< ... in this run
    };


private:

    const word cloudName_;

    //- Case steps between lines
    const label interval_;

    //- Wall clock at the last line
    std::chrono::steady_clock::time_point last_;


public:

    // Constructors

        fiberProgressLog(const word& cloudName, const label interval);


    // Member Functions

        //- A line is due after the nEvolve-th case step
        bool due(const label nEvolve) const
        {
            return nEvolve % interval_ == 0;
        }

        //- The progress line at the current time of runTime
        void write(const Time& runTime, const counts& c);

        //- The profile line (profile on)
        void write(const fiberProfile& profile) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
