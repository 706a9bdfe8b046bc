/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "freeSurfaceModel.H"
#include "flowProviderModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(freeSurfaceModel, 0);
    defineRunTimeSelectionTable(freeSurfaceModel, dictionary);
}

constexpr Foam::scalar Foam::freeSurfaceModel::alphaFree;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::freeSurfaceModel::freeSurfaceModel
(
    const dictionary& dict,
    const word& type
)
:
    coeffs_(dict.subOrEmptyDict(type + "Coeffs"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::freeSurfaceModel::start
(
    const dictionary& dict,
    const flowProviderModel& flow
) const
{
    if (active() && !flow.twoPhase())
    {
        FatalIOErrorInFunction(dict)
            << "freeSurface " << type() << " (keyword freeSurface/model in "
            << dict.name() << ") keeps the fibers in the matrix phase of a"
            << " two-phase flow, but the flow (flowProvider "
            << flow.type() << ") has one phase (no \"phases\" in its"
            << " transportProperties): use freeSurface { model none; }"
            << exit(FatalIOError);
    }
}


// ************************************************************************* //
