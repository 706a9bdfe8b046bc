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
        Info<< "    wallPlanes: patch " << pp.name() << ", point " << c
            << ", normal " << n << endl;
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
    if (planes_.size() > 64)
    {
        WarningInFunction
            << planes_.size() << " wall planes (curved walls?): every segment"
            << " is tested against every plane each step" << endl;
    }
}


// ************************************************************************* //
