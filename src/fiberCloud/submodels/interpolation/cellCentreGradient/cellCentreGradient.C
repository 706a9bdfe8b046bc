/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cellCentreGradient.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcGrad.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace interpolationModels
{
    defineTypeNameAndDebug(cellCentreGradient, 0);
    addToRunTimeSelectionTable
    (
        interpolationModel,
        cellCentreGradient,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::interpolationModels::cellCentreGradient::cellCentreGradient
(
    const dictionary& dict
)
:
    interpolationModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::interpolationModels::cellCentreGradient::update
(
    const volVectorField& U,
    const volVectorField& Omega,
    const volScalarField& eta
)
{
    interpolationModel::update(U, Omega, eta);
    const tmp<volTensorField> tgradU(fvc::grad(U));
    const volTensorField& gradU = tgradU();
    const volVectorField& C = U.mesh().C();
    cells_.resize(U.size());
    forAll(U, celli)
    {
        cellData& c = cells_[celli];
        c.C = C[celli];
        c.U = U[celli];
        c.G = gradU[celli];
        c.Omega = Omega[celli];
        c.eta = eta[celli];
    }
}


void Foam::interpolationModels::cellCentreGradient::sample
(
    const point& at,
    const label celli,
    fiberCore::FlowSample& s
) const
{
    const cellData& c = cells_[celli];
    const vector d(at - c.C);
    const tensor& G = c.G;
    // G_ij = du_j/dx_i: u_i = u_c,i + d_j G_ji
    const vector u(c.U + (d & G));
    const vector& w = c.Omega;
    s.u = fiberCore::Vector3(u.x(), u.y(), u.z());
    s.Omega = fiberCore::Vector3(w.x(), w.y(), w.z());
    s.eta = c.eta;
    for (direction i = 0; i < 3; ++i)
    {
        for (direction j = 0; j < 3; ++j)
        {
            // L_ij = du_i/dx_j = G_ji
            s.gradU(i, j) = G(j, i);
        }
    }
    s.hasGradU = true;
}


// ************************************************************************* //
