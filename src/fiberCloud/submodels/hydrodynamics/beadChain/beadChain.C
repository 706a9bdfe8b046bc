/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "beadChain.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace hydrodynamicsModels
{
    defineTypeNameAndDebug(beadChain, 0);
    addToRunTimeSelectionTable(hydrodynamicsModel, beadChain, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hydrodynamicsModels::beadChain::beadChain(const dictionary& dict)
:
    hydrodynamicsModel(dict, typeName)
{}


// ************************************************************************* //
