/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "noFreeSurface.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace freeSurfaceModels
{
    defineTypeNameAndDebug(noFreeSurface, 0);
    addToRunTimeSelectionTable(freeSurfaceModel, noFreeSurface, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::freeSurfaceModels::noFreeSurface::noFreeSurface(const dictionary& dict)
:
    freeSurfaceModel(dict, typeName)
{}


// ************************************************************************* //
