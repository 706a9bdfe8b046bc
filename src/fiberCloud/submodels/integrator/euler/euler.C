/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "euler.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace integratorModels
{
    defineTypeNameAndDebug(euler, 0);
    addToRunTimeSelectionTable(integratorModel, euler, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::integratorModels::euler::euler(const dictionary& dict)
:
    integratorModel(dict, typeName)
{}


// ************************************************************************* //
