/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "linearHinge.H"
#include "addToRunTimeSelectionTable.H"
#include "Switch.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bendingModels
{
    defineTypeNameAndDebug(linearHinge, 0);
    addToRunTimeSelectionTable(bendingModel, linearHinge, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bendingModels::linearHinge::linearHinge(const dictionary& dict)
:
    bendingModel(dict, typeName),
    implicit_(coeffs_.getOrDefault<bool>("implicit", true))
{
    Info<< "        implicit " << Switch(implicit_) << endl;
}


// ************************************************************************* //
