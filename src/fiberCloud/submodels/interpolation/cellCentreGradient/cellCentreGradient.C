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
    // Not registered: two time levels of one provider may hold one each
    gradU_.reset
    (
        new volTensorField
        (
            IOobject
            (
                "fiberGradU",
                U.instance(),
                U.db(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            fvc::grad(U)
        )
    );
}


void Foam::interpolationModels::cellCentreGradient::sample
(
    const point& at,
    const label celli,
    fiberCore::FlowSample& s
) const
{
    const vector d(at - U_->mesh().C()[celli]);
    const tensor& G = gradU_()[celli];
    // G_ij = du_j/dx_i: u_i = u_c,i + d_j G_ji
    const vector u((*U_)[celli] + (d & G));
    const vector& w = (*Omega_)[celli];
    s.u = fiberCore::Vector3(u.x(), u.y(), u.z());
    s.Omega = fiberCore::Vector3(w.x(), w.y(), w.z());
    s.eta = (*eta_)[celli];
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
