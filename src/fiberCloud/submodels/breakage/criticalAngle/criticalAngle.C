/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "criticalAngle.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace breakageModels
{
    defineTypeNameAndDebug(criticalAngle, 0);
    addToRunTimeSelectionTable(breakageModel, criticalAngle, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::breakageModels::criticalAngle::criticalAngle(const dictionary& dict)
:
    breakageModel(dict, typeName),
    breakage_
    (
        coeffs_.getCheckOrDefault<label>
        (
            "breakagePeriod", 1, labelMinMax::ge(1)
        )
    )
{
    Info<< "    criticalAngle: breakagePeriod " << breakage_.period() << endl;
}


// ************************************************************************* //
