/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::wallModels::wallPlanes

Description
    Planar walls from the mesh's wall patches. The faces of each selected
    patch are grouped into planes (same unit normal to 1e-8, same offset to
    planarTol times the mesh's bounding-box diagonal): one plane per flat
    patch, six for the walls of a box in one patch. A plane goes through
    its faces' area-weighted mean centre with the unit normal -Sf/|Sf|
    (OpenFOAM's face normals point out of the domain; the plane normal
    points into the fluid). The planes are infinite (fiberCore::WallPlane),
    so every cell centre must lie on the fluid side of every plane (a convex
    set of walls: channels, boxes); this is checked at start. A curved wall
    gives one plane per face (a polygonal approximation, checked against
    every segment: a warning above 64 planes). Wall edges are not used: the
    walls of a convex domain meet at convex corners only, where the planes
    suffice. With the excluded-volume law a segment pressed by a load F
    stays within (a/Bev) ln(F/Aev) of the cap-on-face contact.

Usage
    \verbatim
    wall
    {
        model       wallPlanes;
        wallPlanesCoeffs
        {
            // patches   (top bottom);  // default: every patch of type wall
            // planarTol 1e-8;
        }
    }
    \endverbatim

    \table
        Property  | Description                               | Required | Default
        patches   | patch names, groups or regular expressions, each matching a patch | no | all wall patches
        planarTol | plane offset tolerance, relative to the mesh, >= 0 | no | 1e-8
    \endtable

SourceFiles
    wallPlanes.C

\*---------------------------------------------------------------------------*/

#ifndef wallModels_wallPlanes_H
#define wallModels_wallPlanes_H

#include "wallModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace wallModels
{

/*---------------------------------------------------------------------------*\
                          Class wallPlanes Declaration
\*---------------------------------------------------------------------------*/

class wallPlanes
:
    public wallModel
{
    // Private data

        //- One plane per planar wall patch
        std::vector<fiberCore::WallPlane> planes_;


    // Private Member Functions

        //- Add the planes of wall patch pp (offset tolerance tol); stops
        //  when a cell centre of mesh lies behind one
        void addPatchPlanes
        (
            const polyMesh& mesh,
            const polyPatch& pp,
            const scalar tol
        );


public:

    //- Runtime type information
    TypeName("wallPlanes");


    //- Construct from the "wall" dictionary
    wallPlanes(const dictionary& dict, const polyMesh& mesh);

    //- The planes (normals into the fluid)
    const std::vector<fiberCore::WallPlane>& planes() const
    {
        return planes_;
    }

    label contactLoads
    (
        const std::vector<fiberCore::Segment>& segments,
        const std::vector<fiberCore::Vector3>& v,
        const std::vector<fiberCore::Vector3>& w,
        const fiberCore::ContactParameters& par,
        fiberCore::SegmentLoads& loads
    ) override
    {
        static const std::vector<fiberCore::Segment> noEdges;
        return fiberCore::addWallLoads
        (
            segments, v, w, planes_, noEdges, par, loads
        );
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace wallModels
} // End namespace Foam

#endif

// ************************************************************************* //
