/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::wallModel

Description
    Run-time selection of the fiber-wall interaction (MODEL.md "Contacts",
    walls). Walls act through the contact model's excluded-volume law
    (fiberCore::addWallLoads: cap against face at |G| = a, gap ratio
    |G|/a - 1), so an active wall model needs an active contact model.
    "none" has active() == false: no wall forces (a segment pushed beyond a
    wall is then parked on the wall face, status 3, see fiberCloud).

Usage
    \verbatim
    wall
    {
        model       wallPatches;        // none | wallPlanes | wallPatches
    }
    \endverbatim
    A missing "wall" dictionary means "none"; a "wall" dictionary without
    a model stops (it would otherwise run without walls). The patches of a
    model (selectPatches) must each match a patch or patch group: an entry
    that matches none stops with the mesh's wall patches (OpenFOAM's
    patchSet only warns, and the run would go on without that wall).

SourceFiles
    wallModel.C
    wallModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef wallModel_H
#define wallModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "polyMesh.H"
#include "contact/WallContact.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class wallModel Declaration
\*---------------------------------------------------------------------------*/

class wallModel
{
protected:

    //- The \<type\>Coeffs sub-dictionary (empty if absent)
    const dictionary coeffs_;


public:

    //- Runtime type information
    TypeName("wallModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        wallModel,
        dictionary,
        (const dictionary& dict, const polyMesh& mesh),
        (dict, mesh)
    );


    // Constructors

        //- Construct from the concern's dictionary and the model name
        wallModel(const dictionary& dict, const word& type);

        //- Select from the "wall" sub-dictionary of dict (absent:
        //  "none")
        static autoPtr<wallModel> New(const dictionary& dict, const polyMesh& mesh);


    // Static Member Functions

        //- The patches of keyword patches of coeffs (names, groups or
        //  regular expressions; every one must match), default: every
        //  wall patch. An entry that matches nothing stops with a
        //  FatalIOError naming it and the mesh's wall patches
        static labelList selectPatches
        (
            const dictionary& coeffs,
            const polyMesh& mesh
        );


    //- Destructor
    virtual ~wallModel() = default;


    // Member Functions

        //- False only for "none": the cloud then skips the concern
        virtual bool active() const
        {
            return true;
        }

        //- Add the wall contact forces of all segments to loads (v, w:
        //  start-hinge and angular velocities, empty: no friction);
        //  returns the number of contacts
        virtual label contactLoads
        (
            const std::vector<fiberCore::Segment>& segments,
            const std::vector<fiberCore::Vector3>& v,
            const std::vector<fiberCore::Vector3>& w,
            const fiberCore::ContactParameters& par,
            fiberCore::SegmentLoads& loads
        ) = 0;

        //- Place moving walls at time t, the start of the fiber step
        //  whose loads come next (default: the walls do not move)
        virtual void moveTo(const scalar t)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
