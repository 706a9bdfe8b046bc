/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wallPlanes.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"
#include "checkedScalarEntry.H"
#include "wallPolyPatch.H"
#include "SubField.H"
#include "DynamicList.H"
#include "wordRes.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace wallModels
{
    defineTypeNameAndDebug(wallPlanes, 0);
    addToRunTimeSelectionTable(wallModel, wallPlanes, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- Group the faces of pp into planes: same unit normal (to 1e-8) and
    //  same offset n.x (to tol); per plane its normal, the sum of the
    //  area-weighted face centres and the area
    void groupFaces
    (
        const polyPatch& pp,
        const scalar tol,
        DynamicList<vector>& normals,
        DynamicList<vector>& sumACf,
        DynamicList<scalar>& sumA
    )
    {
        const vectorField Sf(pp.faceAreas());
        const vectorField Cf(pp.faceCentres());
        forAll(pp, facei)
        {
            const scalar A = mag(Sf[facei]);
            const vector n = -Sf[facei]/A;
            label g = 0;
            for (; g < normals.size(); ++g)
            {
                if
                (
                    mag(n - normals[g]) < 1e-8
                 && mag(((Cf[facei] - sumACf[g]/sumA[g]) & n)) < tol
                )
                {
                    break;
                }
            }
            if (g == normals.size())
            {
                normals.append(n);
                sumACf.append(Zero);
                sumA.append(0);
            }
            sumACf[g] += A*Cf[facei];
            sumA[g] += A;
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::wallModels::wallPlanes::addPatchPlanes
(
    const polyMesh& mesh,
    const polyPatch& pp,
    const scalar tol
)
{
    // Each group of faces gives one plane through its area-weighted
    // centre. A flat patch gives one plane, the walls of a box in one
    // patch give six
    DynamicList<vector> normals;
    DynamicList<vector> sumACf;
    DynamicList<scalar> sumA;
    groupFaces(pp, tol, normals, sumACf, sumA);

    forAll(normals, g)
    {
        const vector& n = normals[g];
        const point c = sumACf[g]/sumA[g];
        const scalar inside = min((mesh.cellCentres() - c) & n);
        if (inside < -tol)
        {
            FatalIOErrorInFunction(coeffs_)
                << "cell centres lie up to " << -inside << " m behind"
                << " the plane " << c << ", normal " << n << " of wall"
                << " patch " << pp.name() << ": wallPlanes acts through"
                << " infinite planes and needs a convex set of walls"
                << exit(FatalIOError);
        }
        planes_.push_back
        (
            fiberCore::WallPlane
            {
                fiberCore::Vector3(c.x(), c.y(), c.z()),
                fiberCore::Vector3(n.x(), n.y(), n.z())
            }
        );
        planePatch_.push_back(pp.name());
        Info<< "    wallPlanes: patch " << pp.name() << ", point " << c
            << ", normal " << n << endl;
    }
}


void Foam::wallModels::wallPlanes::readMoving
(
    const polyMesh& mesh,
    const scalar tol
)
{
    const dictionary* mv = coeffs_.findDict("moving", keyType::LITERAL);
    if (!mv)
    {
        return;
    }
    planeSpeed_ = 0.5*checkedScalarEntry::get
    (
        *mv, "closingSpeed", checkedScalarEntry::positive(),
        "the closing speed of the moving plates [m/s] (each plane moves at"
        " half of it)"
    );
    startTime_ = mv->getOrDefault<scalar>("startTime", 0, keyType::LITERAL);
    const point c = mesh.bounds().centre();
    centre_ = fiberCore::Vector3(c.x(), c.y(), c.z());

    // The planes of the moving patches, found again by their faces
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    for (const label patchi : selectPatches(*mv, mesh))
    {
        DynamicList<vector> normals;
        DynamicList<vector> sumACf;
        DynamicList<scalar> sumA;
        groupFaces(pbm[patchi], tol, normals, sumACf, sumA);
        forAll(normals, g)
        {
            const point pc = sumACf[g]/sumA[g];
            const fiberCore::Vector3 P(pc.x(), pc.y(), pc.z());
            label found = -1;
            for (size_t k = 0; k < planes_.size(); ++k)
            {
                if ((planes_[k].point - P).norm() <= tol)
                {
                    found = label(k);
                }
            }
            if (found < 0)
            {
                FatalIOErrorInFunction(*mv)
                    << "moving patch " << pbm[patchi].name() << " of "
                    << mv->name() << " is not one of the wall planes:"
                    << " list it under patches as well" << exit(FatalIOError);
            }
            moving_.push_back(found);
            point0_.push_back(planes_[found].point);
            Info<< "    wallPlanes: plane " << pc << " of patch "
                << pbm[patchi].name() << " moves along its normal at "
                << planeSpeed_ << " m/s from time " << startTime_ << endl;
        }
    }
}


void Foam::wallModels::wallPlanes::readVelocity()
{
    const dictionary* vd = coeffs_.findDict("velocity", keyType::LITERAL);
    if (!vd)
    {
        return;
    }
    for (const word& name : vd->toc())
    {
        const vector U = vd->get<vector>(name, keyType::LITERAL);
        label n = 0;
        for (size_t k = 0; k < planes_.size(); ++k)
        {
            if (planePatch_[k] != name)
            {
                continue;
            }
            fiberCore::WallPlane& pl = planes_[k];
            const fiberCore::Vector3 u(U.x(), U.y(), U.z());
            if (std::abs(u.dot(pl.normal)) > 1e-9*u.norm())
            {
                FatalIOErrorInFunction(*vd)
                    << "velocity " << U << " of wall patch " << name
                    << " has a component " << u.dot(pl.normal) << " m/s"
                    << " along the plane's normal: a sliding wall moves in"
                    << " its plane (plates that close: the moving"
                    << " sub-dictionary)" << exit(FatalIOError);
            }
            pl.velocity = u;
            ++n;
        }
        if (n == 0)
        {
            FatalIOErrorInFunction(*vd)
                << "velocity of " << name << ": no wall plane of that patch"
                << " (the planes' patches: " << planePatch_.size()
                << " planes, see the log)" << exit(FatalIOError);
        }
        Info<< "    wallPlanes: patch " << name << " slides at " << U
            << " m/s" << endl;
    }
}


void Foam::wallModels::wallPlanes::moveTo(const scalar t)
{
    for (size_t k = 0; k < moving_.size(); ++k)
    {
        fiberCore::WallPlane& pl = planes_[moving_[k]];
        pl.point = point0_[k] + pl.normal*planeSpeed_*(t - startTime_);
        if ((centre_ - pl.point).dot(pl.normal) <= 0)
        {
            FatalErrorInFunction
                << "time " << t << ": the moving wall plane (normal "
                << vector(pl.normal.x(), pl.normal.y(), pl.normal.z())
                << ") has passed the centre of"
                << " the mesh: the plates have closed; end the run"
                << " before the gap closes" << exit(FatalError);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallModels::wallPlanes::wallPlanes(const dictionary& dict, const polyMesh& mesh)
:
    wallModel(dict, typeName)
{
    const scalar tol =
        checkedScalarEntry::getOrDefault
        (
            coeffs_, "planarTol", 1e-8, checkedScalarEntry::nonNegative(),
            "the distance, relative to the mesh's size, within which wall"
            " faces are one plane"
        )
       *mag(mesh.bounds().span());
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const labelList ids(selectPatches(coeffs_, mesh));

    for (const label patchi : ids)
    {
        addPatchPlanes(mesh, pbm[patchi], tol);
    }
    readMoving(mesh, tol);
    readVelocity();
    if (planes_.size() > 64)
    {
        WarningInFunction
            << planes_.size() << " wall planes (curved walls?): every segment"
            << " is tested against every plane each step" << endl;
    }
}


// ************************************************************************* //
