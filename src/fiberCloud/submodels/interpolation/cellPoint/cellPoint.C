/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cellPoint.H"
#include "addToRunTimeSelectionTable.H"
#include "tetIndices.H"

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
    UInterp_.reset(new interpolator<vector>(U));
    OmegaInterp_.reset(new interpolator<vector>(Omega));
    etaInterp_.reset(new interpolator<scalar>(eta));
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


bool Foam::interpolationModels::cellPoint::sampleInCell
(
    const point& at,
    const label celli,
    fiberCore::FlowSample& s
) const
{
    // cellPointWeight::findTetrahedron's first pass, over the tets of
    // polyMeshTetDecomposition::cellTetIndices in its order
    const polyMesh& mesh = U_->mesh();
    const faceList& faces = mesh.faces();
    const scalar cellVolume = mesh.cellVolumes()[celli];
    const scalar tol = cellPointWeight::tol;
    barycentric w;
    for (const label facei : mesh.cells()[celli])
    {
        const label nPts = faces[facei].size();
        for (label tetPti = 1; tetPti < nPts - 1; ++tetPti)
        {
            const tetIndices tetIs(celli, facei, tetPti);
            const scalar det = tetIs.tet(mesh).pointToBarycentric(at, w);
            if
            (
                mag(det/cellVolume) > tol
             && w[0] + tol > 0
             && w[1] + tol > 0
             && w[2] + tol > 0
             && w[0] + w[1] + w[2] < 1 + tol
            )
            {
                const triFace fv(tetIs.faceTriIs(mesh));
                const vector u(UInterp_->interpolate(w, fv, celli));
                const vector o(OmegaInterp_->interpolate(w, fv, celli));
                s.u = fiberCore::Vector3(u.x(), u.y(), u.z());
                s.Omega = fiberCore::Vector3(o.x(), o.y(), o.z());
                s.eta = etaInterp_->interpolate(w, fv, celli);
                s.hasGradU = false;
                return true;
            }
        }
    }
    return false;
}


// ************************************************************************* //
