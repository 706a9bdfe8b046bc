/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fixedAngle.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace breakageModels
{
    defineTypeNameAndDebug(fixedAngle, 0);
    addToRunTimeSelectionTable(breakageModel, fixedAngle, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::breakageModels::fixedAngle::fixedAngle(const dictionary& dict)
:
    breakageModel(dict, typeName),
    angle_
    (
        coeffs_.getCheck<scalar>
        (
            "angle", scalarMinMax(0, constant::mathematical::pi)
        )
    )
{
    Info<< "    fixedAngle: angle " << angle_ << " rad" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::breakageModels::fixedAngle::breakFibers
(
    fiberCore::FiberSet& fibers,
    const label
) const
{
    label cuts = 0;
    // Backwards: a split inserts fiber f + 1 and leaves lower indices alone
    for (int f = fibers.nFibers() - 1; f >= 0; --f)
    {
        for (int h = fibers.nSegments(f) - 1; h >= 1; --h)
        {
            if (fibers.hingeAngle(f, h) > angle_)
            {
                fibers.splitFiber(f, h);
                ++cuts;
            }
        }
    }
    return cuts;
}


// ************************************************************************* //
