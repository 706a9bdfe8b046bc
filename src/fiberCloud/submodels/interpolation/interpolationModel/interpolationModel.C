/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "interpolationModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(interpolationModel, 0);
    defineRunTimeSelectionTable(interpolationModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::interpolationModel::interpolationModel(const dictionary&)
:
    U_(nullptr),
    Omega_(nullptr),
    eta_(nullptr)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::interpolationModel::update
(
    const volVectorField& U,
    const volVectorField& Omega,
    const volScalarField& eta
)
{
    U_ = &U;
    Omega_ = &Omega;
    eta_ = &eta;
}


void Foam::interpolationModel::cellValue
(
    const label celli,
    fiberCore::FlowSample& s
) const
{
    const vector& u = (*U_)[celli];
    const vector& w = (*Omega_)[celli];
    s.u = fiberCore::Vector3(u.x(), u.y(), u.z());
    s.Omega = fiberCore::Vector3(w.x(), w.y(), w.z());
    s.eta = (*eta_)[celli];
    s.hasGradU = false;
}


// ************************************************************************* //
