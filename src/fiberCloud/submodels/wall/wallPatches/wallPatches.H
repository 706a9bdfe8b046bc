/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::wallModels::wallPatches

Description
    Walls of any shape from the mesh's wall patches: curved, non-convex,
    with steps, ribs and corners (MODEL.md "Contacts", walls). The faces of
    the selected patches are triangulated (a triangle as it is, a quad by
    the fan from its first point, a larger polygon by the fan from its
    centre, so that non-planar faces are followed), oriented with the
    normal into the fluid, and handed with their mesh point labels (shared
    edges between patches stay shared) to fiberCore::WallMesh, which builds
    a uniform grid over them once, at the first step (cell edge: the
    longest segment plus twice the cut-off distance, unless given).

    Per step each segment meets only the triangles of the grid cells its
    axis box (grown by the cut-off) overlaps: O(1) per segment. The law is
    the wallPlanes one (excluded volume F(h), h = d/a - 1, friction when
    on, parameters of the contact and friction models); on a flat wall the
    load is the wallPlanes load. Edges and corners: one contact per wall
    region, each a local minimum of the axis-wall distance (see
    fiberCore::WallMesh and docs/core-contact.md section 8): a step's
    convex edge pushes once, continuously with its faces; the facets of a
    curved wall are one region; the two walls of a concave corner each
    push. Walls are at rest (moving walls are not done).

Usage
    \verbatim
    wall
    {
        model       wallPatches;
        wallPatchesCoeffs
        {
            // patches   (walls "rib.*");   // default: every wall patch
            // cellSize  0.01;              // default: l_max + 2 (1 + hCut) a
        }
    }
    \endverbatim

    \table
        Property | Description                            | Required | Default
        patches  | patch names, groups or regular expressions, each matching a patch | no  | all wall patches
        cellSize | grid cell edge [m] (cost only), >= 0 (0: default) | no  | l_max + 2 (1 + hCut) a_max
    \endtable

SourceFiles
    wallPatches.C

\*---------------------------------------------------------------------------*/

#ifndef wallModels_wallPatches_H
#define wallModels_wallPatches_H

#include "wallModel.H"
#include "contact/WallMesh.H"

#include <array>
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace wallModels
{

/*---------------------------------------------------------------------------*\
                         Class wallPatches Declaration
\*---------------------------------------------------------------------------*/

class wallPatches
:
    public wallModel
{
    //- Triangle points and triangles (normal into the fluid)
    std::vector<fiberCore::Vector3> points_;
    std::vector<std::array<int, 3>> triangles_;

    //- Grid cell edge from the dictionary (0: from the segments)
    scalar cellSize_;

    //- The triangulated walls and their grid, built at the first call
    std::unique_ptr<fiberCore::WallMesh> walls_;

    //- The mesh (its U, where the case has one: the walls' velocity)
    const polyMesh& mesh_;

    //- Patch and patch face of each triangle
    std::vector<std::array<label, 2>> triFace_;

    //- Workspace: the velocity of each triangle
    std::vector<fiberCore::Vector3> velocity_;

    //- The walls' velocity from the case's U on the patches (none: at
    //  rest)
    void updateVelocities();


public:

    //- Runtime type information
    TypeName("wallPatches");


    //- Construct from the "wall" dictionary
    wallPatches(const dictionary& dict, const polyMesh& mesh);

    label contactLoads
    (
        const std::vector<fiberCore::Segment>& segments,
        const std::vector<fiberCore::Vector3>& v,
        const std::vector<fiberCore::Vector3>& w,
        const fiberCore::ContactParameters& par,
        fiberCore::SegmentLoads& loads
    ) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace wallModels
} // End namespace Foam

#endif

// ************************************************************************* //
