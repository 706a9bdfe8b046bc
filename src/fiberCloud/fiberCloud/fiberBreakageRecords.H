/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberBreakageRecords

Description
    The breakage event log: one line per cut, appended at the step that
    made it, to postProcessing/<cloud>/<startTime>/breakage.csv:

        time,parentId,childId0,childId1,hinge,theta,thetaCrit,x,y,z

    time: the end of the step [s]; parentId: the cut fiber's id before the
    step's cuts; childId0, childId1: the pieces before and after the cut
    (after all the step's cuts, so every child id is a fiber of the
    cloud); hinge: the cut hinge's index in the parent (1..N-1); theta:
    its angle [rad]; thetaCrit: the law's critical angle [rad] ("nan" for
    a law that does not report one); x y z: the hinge position [m] (in
    the unwrapped chain of the parent). 17 significant digits: theta >
    thetaCrit holds in the file as it did in the check. The file is opened
    at the first cut (no cut, no file); a restart starts its own file in
    its start time's folder. Master only. Reads only the core's records
    (fiberCore::HingeCut, filled by breakageModel::breakAndRecord).

SourceFiles
    fiberBreakageRecords.C

\*---------------------------------------------------------------------------*/

#ifndef fiberBreakageRecords_H
#define fiberBreakageRecords_H

#include "Time.H"
#include "OFstream.H"
#include "autoPtr.H"
#include "breakage/HingeBreakage.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class fiberBreakageRecords Declaration
\*---------------------------------------------------------------------------*/

class fiberBreakageRecords
{
    // Private data

        const Time& runTime_;
        const word cloudName_;

        //- The file (opened at the first cut)
        autoPtr<OFstream> file_;


public:

    // Constructors

        fiberBreakageRecords(const Time& runTime, const word& cloudName);


    // Member Functions

        //- The file's path
        fileName path() const;

        //- Append the cuts made at time t
        void write
        (
            const std::vector<fiberCore::HingeCut>& cuts,
            const scalar t
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
