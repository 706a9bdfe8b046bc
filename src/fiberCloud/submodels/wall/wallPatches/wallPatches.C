/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wallPatches.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"
#include "checkedScalarEntry.H"
#include "wallPolyPatch.H"
#include "wordRes.H"
#include "Map.H"
#include "volFields.H"

#include <exception>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace wallModels
{
    defineTypeNameAndDebug(wallPatches, 0);
    addToRunTimeSelectionTable(wallModel, wallPatches, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallModels::wallPatches::wallPatches
(
    const dictionary& dict,
    const polyMesh& mesh
)
:
    wallModel(dict, typeName),
    cellSize_
    (
        checkedScalarEntry::getOrDefault
        (
            coeffs_, "cellSize", 0, checkedScalarEntry::nonNegative(),
            "the edge of the wall search grid's cells [m] (0: the longest"
            " segment plus twice the contact cut-off)"
        )
    ),
    mesh_(mesh)
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const labelList ids(selectPatches(coeffs_, mesh));

    // Mesh point label -> triangle point: patches that meet share their
    // edge points, so an edge between two patches has both triangles
    const pointField& pts = mesh.points();
    Map<label> pointId;
    auto id = [&](const label pointi)
    {
        auto iter = pointId.cfind(pointi);
        if (iter.found())
        {
            return int(*iter);
        }
        const int k = int(points_.size());
        pointId.insert(pointi, k);
        const point& p = pts[pointi];
        points_.push_back(fiberCore::Vector3(p.x(), p.y(), p.z()));
        return k;
    };

    label nFaces = 0;
    for (const label patchi : ids)
    {
        const polyPatch& pp = pbm[patchi];
        nFaces += pp.size();
        forAll(pp, facei)
        {
            // OpenFOAM's boundary faces point out of the domain: reversed
            // triangles point into the fluid
            const face& f = pp[facei];
            if (f.size() <= 4)
            {
                for (label k = 1; k + 1 < f.size(); ++k)
                {
                    triangles_.push_back({id(f[0]), id(f[k + 1]), id(f[k])});
                    triFace_.push_back({patchi, facei});
                }
            }
            else
            {
                const point c = f.centre(pts);
                const int ic = int(points_.size());
                points_.push_back(fiberCore::Vector3(c.x(), c.y(), c.z()));
                forAll(f, k)
                {
                    triangles_.push_back({ic, id(f.nextLabel(k)), id(f[k])});
                    triFace_.push_back({patchi, facei});
                }
            }
        }
        Info<< "    wallPatches: patch " << pp.name() << ", " << pp.size()
            << " faces" << endl;
    }
    Info<< "    wallPatches: " << nFaces << " faces, " << triangles_.size()
        << " triangles" << endl;
    if (triangles_.empty())
    {
        WarningInFunction
            << "no wall faces selected: no wall contact" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::wallModels::wallPatches::contactLoads
(
    const std::vector<fiberCore::Segment>& segments,
    const std::vector<fiberCore::Vector3>& v,
    const std::vector<fiberCore::Vector3>& w,
    const fiberCore::ContactParameters& par,
    fiberCore::SegmentLoads& loads
)
{
    if (segments.empty())
    {
        return 0;
    }
    if (!walls_)
    {
        // Grid cells as large as a segment's axis box grown by the cut-off:
        // each segment visits at most 8 cells
        scalar h = cellSize_;
        if (h <= 0)
        {
            for (const fiberCore::Segment& s : segments)
            {
                h = max(h, s.l + 2*par.ev.cutoffDistance(s.a, 0, s.a));
            }
        }
        try
        {
            walls_.reset(new fiberCore::WallMesh(points_, triangles_, h));
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << "wallPatches: " << e.what() << exit(FatalError);
        }
        const std::array<int, 3>& n = walls_->nCells();
        Info<< "    wallPatches: " << walls_->nTriangles() << " triangles, "
            << walls_->nEdges() << " edges (" << walls_->nOpenEdges()
            << " open), grid " << n[0] << " x " << n[1] << " x " << n[2]
            << " cells of " << h << " m" << endl;
    }
    updateVelocities();
    return walls_->addLoads(segments, v, w, par, loads);
}


void Foam::wallModels::wallPatches::updateVelocities()
{
    // A moving wall (a Couette cell's): the patch values of the case's U,
    // their part along the wall (fixedValue on a wall patch is the wall's
    // velocity); no U registered (analytic flows): at rest
    if (!mesh_.foundObject<volVectorField>("U"))
    {
        return;
    }
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    velocity_.resize(triFace_.size());
    bool moving = false;
    for (std::size_t t = 0; t < triFace_.size(); ++t)
    {
        const vector& u = U.boundaryField()[triFace_[t][0]][triFace_[t][1]];
        velocity_[t] = fiberCore::Vector3(u.x(), u.y(), u.z());
        moving = moving || mag(u) > 0;
    }
    walls_->setVelocities(moving ? velocity_ : std::vector<fiberCore::Vector3>());
}


// ************************************************************************* //
