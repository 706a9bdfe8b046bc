/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberCrossingRecords

Description
    The records of the fibers that leave through an outlet or cross a named
    plane: one CSV per outlet patch and per plane,
    postProcessing/<cloud>/<startTime>/crossings_<name>.csv, a row per
    fiber and crossing:

        time,fiberId,x,y,z,contourLength,nSegments,direction

    time: the end of the fiber step; (x y z): the crossing point (an
    outlet: the mean of the segment particles parked on the outlet faces;
    a plane: the centre of mass at the end of the step projected onto the
    plane); direction: +1 along the plane's normal, -1 against it, +1 for
    an outlet.

    Outlets (keyword outletPatches in constant/<cloud>Properties, a list of
    patch names or regular expressions): by default the patches of type
    "patch" whose mean U.n_f, sampled from the flow provider just inside
    each face (a tenth of the way from the face centre to its cell centre)
    at the start time, is positive (outflow). The list is stated in the log
    at start-up.

    Planes and faceZones (optional dictionary crossings { <name> { point
    (..); normal (..); } <name> { faceZone <zone>; } ... }): a fiber
    crosses when its centre of mass (of the unwrapped chain) changes side
    between the start and the end of a fiber step: of the plane, or of one
    of the zone's faces through that face (the straight path of the centre
    meets the face; direction +1 along the face's normal in the zone's
    orientation, flipMap applied). A faceZone bounds the surface (a gate's
    cross-section, one cavity's entry), a plane spans the domain. Each
    fiber is recorded once per surface and direction in a run (a fiber
    that goes back and forth is recorded at most twice; a fiber born by a
    split in a step is tested from its next step on).

SourceFiles
    fiberCrossingRecords.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCrossingRecords_H
#define fiberCrossingRecords_H

#include "fvMesh.H"
#include "OFstream.H"
#include "HashSet.H"
#include "Map.H"
#include "PtrList.H"
#include "state/FiberSet.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class flowProviderModel;

/*---------------------------------------------------------------------------*\
                     Class fiberCrossingRecords Declaration
\*---------------------------------------------------------------------------*/

class fiberCrossingRecords
{
public:

    //- A fiber removed at an outlet in a step (fiberChainMap::scatter)
    struct outletExit
    {
        label fiberId;
        label patchi;
        point place;
        scalar length;
        label nSegments;
    };


private:

    // Private data

        const fvMesh& mesh_;

        const word cloudName_;

        //- Per patch: an outlet
        boolList isOutlet_;

        //- Per patch: fibers removed there in this run
        labelList nExits_;

        //- The surfaces: planes (zone -1: point, unit normal) and faceZones
        wordList planeNames_;
        List<point> planePoints_;
        List<vector> planeNormals_;
        labelList planeZones_;
        List<boundBox> zoneBoxes_;

        //- Per plane: 2 fiberId + (direction > 0) already recorded
        List<labelHashSet> crossed_;

        //- Per fiber id: the centre of mass at the start of the step
        Map<point> before_;

        //- The open files (per patch, then per plane)
        PtrList<OFstream> patchFiles_;
        PtrList<OFstream> planeFiles_;


    // Private Member Functions

        OFstream& file(PtrList<OFstream>& files, const label i, const word& n);

        static point centre(const fiberCore::FiberSet& all, const int f);

        //- The outlets: outletPatches, or the "patch" patches with outflow
        //  sampled at t
        wordRes readOutlets
        (
            const dictionary& dict,
            const flowProviderModel& flow,
            const scalar t
        );

        //- The surfaces of the crossings dictionary
        void readSurfaces(const dictionary& dict);

        //- Where the centre's path from a to b crosses surface j: the
        //  direction (+1, -1; 0: no crossing) and the point q
        label crossing
        (
            const label j,
            const point& a,
            const point& b,
            point& q
        ) const;


public:

    // Constructors

        //- From the cloud's properties; decides the outlets with the flow
        //  sampled at time t (patches of type "patch" with outflow, unless
        //  outletPatches lists them)
        fiberCrossingRecords
        (
            const fvMesh& mesh,
            const word& cloudName,
            const dictionary& dict,
            const flowProviderModel& flow,
            const scalar t
        );


    // Member Functions

        //- Per patch: an outlet
        const boolList& isOutlet() const
        {
            return isOutlet_;
        }

        //- There are planes to test
        bool planes() const
        {
            return planeNames_.size();
        }

        //- The centres of mass at the start of a step (after gather)
        void beforeStep(const fiberCore::FiberSet& all);

        //- After scatter: the outlet exits of the step and the plane
        //  crossings of the fibers (as the step left them), at time t
        void afterStep
        (
            const fiberCore::FiberSet& all,
            const std::vector<outletExit>& exits,
            const scalar t
        );

        //- The number of fibers removed per outlet in this run, one line
        void writeCounts(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
