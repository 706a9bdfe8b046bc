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

    Moving planes (the mould plates of tutorials/compressionMolding,
    dissertation 4.2): the planes of the patches in moving/patches advance
    along their normals (into the fluid) at closingSpeed/2 from startTime,
        point(t) = point0 + n closingSpeed/2 (t - startTime),
    so two facing plates close their gap at closingSpeed, with the
    analytic squeeze flow's w = z hdot/h at the plates (flowProvider
    analytic, flow squeeze, the same closingSpeed and startTime). They are
    placed at the start time of each fiber step. Moving planes must not
    cross: the run stops when a moving plane passes the centre of the
    mesh's bounding box.

    Sliding planes (the walls of a Couette cell, tutorials/shearCell): the
    velocity sub-dictionary gives a patch's wall velocity, in its own
    plane, which the wall friction and the implicit contact response use
    (the slip is the segment's velocity relative to the wall's). A
    component along the normal stops with a FatalIOError (plates that
    move along their normal are the moving sub-dictionary's).

Usage
    \verbatim
    wall
    {
        model       wallPlanes;
        wallPlanesCoeffs
        {
            // patches   (top bottom);  // default: every patch of type wall
            // planarTol 1e-8;
            // moving                      // optional: closing plates
            // {
            //     patches      (top bottom);
            //     closingSpeed 0.01;       // [m/s] gap closing speed
            //     startTime    0;          // [s]
            // }
            // velocity                    // optional: sliding walls
            // {
            //     top      ( 0.0019 0 0); // [m/s], in the plane
            //     bottom   (-0.0019 0 0);
            // }
        }
    }
    \endverbatim

    \table
        Property  | Description                               | Required | Default
        patches   | patch names, groups or regular expressions, each matching a patch | no | all wall patches
        planarTol | plane offset tolerance, relative to the mesh, >= 0 | no | 1e-8
        moving    | sub-dictionary: closing plates       | no | none
        velocity  | sub-dictionary: patch name, its wall velocity [m/s] | no | at rest
    \endtable

    \table
        moving keyword | Description                      | Required | Default
        patches   | the moving patches (names, groups, regular expressions) | yes |
        closingSpeed | gap closing speed [m/s], > 0 (each plane: half) | yes |
        startTime | time at which the planes are at their patches [s] | no | 0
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

        //- The patch of each plane
        std::vector<word> planePatch_;

        //- Moving planes: their indices in planes_, initial points
        std::vector<label> moving_;
        std::vector<fiberCore::Vector3> point0_;

        //- Plane speed (closingSpeed/2) [m/s] and start time [s]
        scalar planeSpeed_ = 0;
        scalar startTime_ = 0;

        //- Centre of the mesh's bounding box (moving planes stop there)
        fiberCore::Vector3 centre_;


    // Private Member Functions

        //- Add the planes of wall patch pp (offset tolerance tol); stops
        //  when a cell centre of mesh lies behind one
        void addPatchPlanes
        (
            const polyMesh& mesh,
            const polyPatch& pp,
            const scalar tol
        );

        //- Read the moving sub-dictionary and mark the moving planes
        void readMoving(const polyMesh& mesh, const scalar tol);

        //- Read the velocity sub-dictionary (sliding walls)
        void readVelocity();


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

    //- Place the moving planes at time t
    void moveTo(const scalar t) override;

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
