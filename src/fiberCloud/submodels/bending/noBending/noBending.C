/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "noBending.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bendingModels
{
    defineTypeNameAndDebug(noBending, 0);
    addToRunTimeSelectionTable(bendingModel, noBending, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bendingModels::noBending::noBending(const dictionary& dict)
:
    bendingModel(dict, typeName)
{}


// ************************************************************************* //
