/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberOrientationRecords

Description
    One line per fiber every orientationInterval case steps (and at the
    first step) in postProcessing/<cloud>/<startTime>/orientations.dat:
    time, fiberId, nSegments, the unit end-to-end vector, the direction of
    segment 0, the largest hinge angle and the centre of mass of the
    unwrapped chain. Master only. Reads the core's FiberSet, nothing else:
    it needs no particle and no mesh field.

SourceFiles
    fiberOrientationRecords.C

\*---------------------------------------------------------------------------*/

#ifndef fiberOrientationRecords_H
#define fiberOrientationRecords_H

#include "Time.H"
#include "OFstream.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace fiberCore
{
    class FiberSet;
}

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class fiberOrientationRecords Declaration
\*---------------------------------------------------------------------------*/

class fiberOrientationRecords
{
    // Private data

        const Time& runTime_;
        const word cloudName_;

        //- Case steps between records (0: off)
        const label interval_;

        //- The file (opened at the first record)
        autoPtr<OFstream> file_;


public:

    // Constructors

        fiberOrientationRecords
        (
            const Time& runTime,
            const word& cloudName,
            const label interval
        );


    // Member Functions

        //- Records on at all
        bool on() const
        {
            return interval_ > 0;
        }

        //- A record is due after the nEvolve-th case step
        bool due(const label nEvolve) const
        {
            return interval_ > 0 && nEvolve % interval_ == 0;
        }

        //- Append one record per fiber at time t
        void write(const fiberCore::FiberSet& fibers, const scalar t);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
