/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "noWall.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace wallModels
{
    defineTypeNameAndDebug(noWall, 0);
    addToRunTimeSelectionTable(wallModel, noWall, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallModels::noWall::noWall(const dictionary& dict, const polyMesh& mesh)
:
    wallModel(dict, typeName)
{}


// ************************************************************************* //
