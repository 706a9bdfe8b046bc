/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::breakageModels::fixedAngle

Description
    A breakage law from a user's own library (the example of
    docs/openfoam-layer.md "Adding a law"): every hinge bent beyond a fixed
    angle breaks, whatever the material. Nothing in fiberCloud knows it:
    it registers itself in breakageModel's selection table when the
    library is loaded (libs in system/controlDict).

Usage
    \verbatim
    breakage
    {
        model       fixedAngle;
        fixedAngleCoeffs { angle 0.2; }     // [rad]
    }
    \endverbatim

SourceFiles
    fixedAngle.C

\*---------------------------------------------------------------------------*/

#ifndef breakageModels_fixedAngle_H
#define breakageModels_fixedAngle_H

#include "breakageModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace breakageModels
{

/*---------------------------------------------------------------------------*\
                          Class fixedAngle Declaration
\*---------------------------------------------------------------------------*/

class fixedAngle
:
    public breakageModel
{
    //- The breaking angle [rad]
    const scalar angle_;


public:

    //- Runtime type information
    TypeName("fixedAngle");


    //- Construct from the "breakage" dictionary
    explicit fixedAngle(const dictionary& dict);


    //- Cut every hinge bent beyond the angle, on every step
    label breakFibers
    (
        fiberCore::FiberSet& fibers,
        const label step
    ) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace breakageModels
} // End namespace Foam

#endif

// ************************************************************************* //
