/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cellPoint.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace interpolationModels
{
    defineTypeNameAndDebug(cellPoint, 0);
    addToRunTimeSelectionTable(interpolationModel, cellPoint, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::interpolationModels::cellPoint::cellPoint(const dictionary& dict)
:
    interpolationModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::interpolationModels::cellPoint::update
(
    const volVectorField& U,
    const volVectorField& Omega,
    const volScalarField& eta
)
{
    interpolationModel::update(U, Omega, eta);
    // The point values are made here, once per field state
    UInterp_.reset(new interpolationCellPoint<vector>(U));
    OmegaInterp_.reset(new interpolationCellPoint<vector>(Omega));
    etaInterp_.reset(new interpolationCellPoint<scalar>(eta));
}


void Foam::interpolationModels::cellPoint::sample
(
    const point& at,
    const label celli,
    fiberCore::FlowSample& s
) const
{
    const cellPointWeight cpw(U_->mesh(), at, celli);
    const vector u(UInterp_->interpolate(cpw));
    const vector w(OmegaInterp_->interpolate(cpw));
    s.u = fiberCore::Vector3(u.x(), u.y(), u.z());
    s.Omega = fiberCore::Vector3(w.x(), w.y(), w.z());
    s.eta = etaInterp_->interpolate(cpw);
    s.hasGradU = false;
}


// ************************************************************************* //
