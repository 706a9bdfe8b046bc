/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "noBreakage.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace breakageModels
{
    defineTypeNameAndDebug(noBreakage, 0);
    addToRunTimeSelectionTable(breakageModel, noBreakage, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::breakageModels::noBreakage::noBreakage(const dictionary& dict)
:
    breakageModel(dict, typeName)
{}


// ************************************************************************* //
