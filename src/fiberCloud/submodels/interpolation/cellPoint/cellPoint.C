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
    interpolationModel(dict),
    cacheMesh_(nullptr)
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
    // The tet cache is the mesh's: made again only for a new or moved mesh
    const polyMesh& mesh = U.mesh();
    if (cacheMesh_ != &mesh || mesh.changing())
    {
        cacheMesh_ = &mesh;
        tetStart_.assign(mesh.nCells(), -1);
        tetCount_.assign(mesh.nCells(), 0);
        tets_.clear();
        // Room for every cell's tets (address space: the pages are
        // touched only as cells are tried), so the cache is not copied
        label nTets = 0;
        forAll(mesh.faces(), facei)
        {
            nTets += (mesh.faces()[facei].size() - 2)
                *(mesh.isInternalFace(facei) ? 2 : 1);
        }
        tets_.reserve(nTets);
    }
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


const Foam::interpolationModels::cellPoint::cachedTet*
Foam::interpolationModels::cellPoint::cellTets
(
    const label celli,
    label& n
) const
{
    if (tetStart_[celli] < 0)
    {
        // polyMeshTetDecomposition::cellTetIndices' tets in its order, with
        // the arithmetic of tetrahedron::pointToBarycentric up to the
        // product with x - d
        const polyMesh& mesh = *cacheMesh_;
        const faceList& faces = mesh.faces();
        const scalar cellVolume = mesh.cellVolumes()[celli];
        tetStart_[celli] = tets_.size();
        for (const label facei : mesh.cells()[celli])
        {
            const label nPts = faces[facei].size();
            for (label tetPti = 1; tetPti < nPts - 1; ++tetPti)
            {
                const tetIndices tetIs(celli, facei, tetPti);
                const tetPointRef tet(tetIs.tet(mesh));
                const vector e0(tet.a() - tet.d());
                const vector e1(tet.b() - tet.d());
                const vector e2(tet.c() - tet.d());
                const tensor t
                (
                    e0.x(), e1.x(), e2.x(),
                    e0.y(), e1.y(), e2.y(),
                    e0.z(), e1.z(), e2.z()
                );
                const scalar detT = det(t);
                cachedTet ct;
                ct.degenerate = Foam::mag(detT) < SMALL;
                ct.invT = ct.degenerate ? tensor::zero : inv(t, detT);
                ct.detRel = mag(detT/cellVolume);
                ct.fv = tetIs.faceTriIs(mesh);
                tets_.push_back(ct);
            }
        }
        tetCount_[celli] = tets_.size() - tetStart_[celli];
    }
    n = tetCount_[celli];
    return tets_.data() + tetStart_[celli];
}


bool Foam::interpolationModels::cellPoint::sampleInCell
(
    const point& at,
    const label celli,
    fiberCore::FlowSample& s
) const
{
    // cellPointWeight::findTetrahedron's first pass, over the tets of
    // polyMeshTetDecomposition::cellTetIndices in its order, on the cached
    // tets: the same test on the same barycentric coordinates
    const pointField& points = cacheMesh_->points();
    const scalar tol = cellPointWeight::tol;
    label n = 0;
    const cachedTet* tets = cellTets(celli, n);
    barycentric w;
    for (label i = 0; i < n; ++i)
    {
        const cachedTet& ct = tets[i];
        if (!(ct.detRel > tol))
        {
            continue;
        }
        if (ct.degenerate)
        {
            w = barycentric(0.25, 0.25, 0.25, 0.25);
        }
        else
        {
            const vector res = ct.invT & (at - points[ct.fv[2]]);
            w[0] = res.x();
            w[1] = res.y();
            w[2] = res.z();
            w[3] = 1 - cmptSum(res);
        }
        if
        (
            w[0] + tol > 0
         && w[1] + tol > 0
         && w[2] + tol > 0
         && w[0] + w[1] + w[2] < 1 + tol
        )
        {
            const vector u(UInterp_->interpolate(w, ct.fv, celli));
            const vector o(OmegaInterp_->interpolate(w, ct.fv, celli));
            s.u = fiberCore::Vector3(u.x(), u.y(), u.z());
            s.Omega = fiberCore::Vector3(o.x(), o.y(), o.z());
            s.eta = etaInterp_->interpolate(w, ct.fv, celli);
            s.hasGradU = false;
            return true;
        }
    }
    return false;
}


// ************************************************************************* //
