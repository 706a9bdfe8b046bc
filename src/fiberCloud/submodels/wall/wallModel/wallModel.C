/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wallModel.H"
#include "wallPolyPatch.H"
#include "wordRes.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(wallModel, 0);
    defineRunTimeSelectionTable(wallModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallModel::wallModel(const dictionary& dict, const word& type)
:
    coeffs_(dict.subOrEmptyDict(type + "Coeffs"))
{}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::labelList Foam::wallModel::selectPatches
(
    const dictionary& coeffs,
    const polyMesh& mesh
)
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    DynamicList<label> wallIds;
    DynamicList<word> walls;
    forAll(pbm, patchi)
    {
        if (isA<wallPolyPatch>(pbm[patchi]))
        {
            wallIds.append(patchi);
            walls.append(pbm[patchi].name());
        }
    }

    if (!coeffs.found("patches", keyType::LITERAL))
    {
        return labelList(std::move(wallIds));
    }

    // Each entry on its own: OpenFOAM's patchSet only warns about a name
    // that matches nothing, and the run would go on without that wall
    const wordRes names(coeffs.get<wordRes>("patches", keyType::LITERAL));
    labelHashSet ids;
    DynamicList<wordRe> unknown;
    for (const wordRe& name : names)
    {
        const List<wordRe> single(1, name);
        const labelHashSet one(pbm.patchSet(single, false, true));
        if (one.empty())
        {
            unknown.append(name);
        }
        ids |= one;
    }
    if (unknown.size())
    {
        FatalIOErrorInFunction(coeffs)
            << "Keyword patches in " << coeffs.name() << ":";
        for (const wordRe& name : unknown)
        {
            FatalIOError << ' ' << name;
        }
        FatalIOError
            << (unknown.size() == 1 ? " matches" : " match")
            << " no patch or patch group of the mesh." << nl
            << "Its wall patches: " << flatOutput(walls) << nl
            << "All its patches: " << flatOutput(pbm.names()) << nl
            << "(leave out patches for every wall patch)"
            << exit(FatalIOError);
    }
    if (names.empty())
    {
        FatalIOErrorInFunction(coeffs)
            << "Keyword patches in " << coeffs.name() << " is an empty list."
            << nl << "The mesh's wall patches: " << flatOutput(walls) << nl
            << "(leave out patches for every wall patch, or select wall none)"
            << exit(FatalIOError);
    }
    return ids.sortedToc();
}

// ************************************************************************* //
