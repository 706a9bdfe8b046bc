/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "breakageModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(breakageModel, 0);
    defineRunTimeSelectionTable(breakageModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::breakageModel::breakageModel(const dictionary& dict, const word& type)
:
    coeffs_(dict.subOrEmptyDict(type + "Coeffs"))
{}

// ************************************************************************* //
