/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::breakageModels::criticalAngle

Description
    A hinge breaks when its angle exceeds theta_crit = 2 sigmaU l_h/(E d),
    l_h = (l_{i-1} + l_i)/2 (surface bending stress E d theta/(2 l_h) at
    sigmaU), checked on the steps that are multiples of breakagePeriod
    (the step counter is kept across restarts). All over-critical hinges
    of a fiber are cut at once; total length and segment geometry are
    unchanged by the split.

Usage
    \verbatim
    breakage
    {
        model       criticalAngle;
        criticalAngleCoeffs { breakagePeriod 1; }
    }
    \endverbatim

    \table
        Property       | Description              | Required | Default
        breakagePeriod | steps between checks     | no       | 1
    \endtable

SourceFiles
    criticalAngle.C

\*---------------------------------------------------------------------------*/

#ifndef breakageModels_criticalAngle_H
#define breakageModels_criticalAngle_H

#include "breakageModel.H"
#include "breakage/HingeBreakage.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace breakageModels
{

/*---------------------------------------------------------------------------*\
                          Class criticalAngle Declaration
\*---------------------------------------------------------------------------*/

class criticalAngle
:
    public breakageModel
{
    //- The core's hinge check, on steps that are multiples of
    //  breakagePeriod
    const fiberCore::HingeBreakage breakage_;


public:

    //- Runtime type information
    TypeName("criticalAngle");


    //- Construct from the "breakage" dictionary
    explicit criticalAngle(const dictionary& dict);

    label breakFibers
    (
        fiberCore::FiberSet& fibers,
        const label step
    ) const override
    {
        return breakage_.check(fibers, step);
    }

    //- The same cuts, recorded with theta_crit
    label breakAndRecord
    (
        fiberCore::FiberSet& fibers,
        const label step,
        std::vector<fiberCore::HingeCut>& cuts
    ) const override
    {
        return breakage_.check(fibers, step, &cuts);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace breakageModels
} // End namespace Foam

#endif

// ************************************************************************* //
