/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "adamsBashforth2.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace integratorModels
{
    defineTypeNameAndDebug(adamsBashforth2, 0);
    addToRunTimeSelectionTable(integratorModel, adamsBashforth2, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::integratorModels::adamsBashforth2::adamsBashforth2(const dictionary& dict)
:
    integratorModel(dict, typeName)
{}


// ************************************************************************* //
