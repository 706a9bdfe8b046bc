/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hydrodynamicsModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(hydrodynamicsModel, 0);
    defineRunTimeSelectionTable(hydrodynamicsModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hydrodynamicsModel::hydrodynamicsModel
(
    const dictionary& dict,
    const word& type
)
:
    coeffs_(dict.subOrEmptyDict(type + "Coeffs"))
{}


// ************************************************************************* //
