/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberCloud

Description
    The cloud of fiber segments (one particle per rigid segment, see
    fiberSegment). Reads its Lagrangian fields from the current time's
    lagrangian/<cloudName>/ and writes them at write times, with the
    uniform/lagrangian/<cloudName>/cloudProperties that ParaView's reader
    needs.

    This is the plumbing only: the fiber dynamics (flow sampling, chain
    solve, bending, contact, breakage) come with the numerical core and the
    sub-models; until then the cloud does not move.

Usage
    fiberCloud cloud(mesh);                 // reads lagrangian/fiberCloud
    fiberCloud cloud(mesh, "fibers", false);// empty cloud named "fibers"
    cloud.addSegment(centre, fiberId, segI, p, l, d);

SourceFiles
    fiberCloud.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCloud_H
#define fiberCloud_H

#include "Cloud.H"
#include "fvMesh.H"
#include "fiberSegment.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class fiberCloud Declaration
\*---------------------------------------------------------------------------*/

class fiberCloud
:
    public Cloud<fiberSegment>
{
    // Private data

        const fvMesh& mesh_;


public:

    //- The default cloud name
    static const word defaultName;


    // Constructors

        //- Construct from mesh, reading the cloud if readFields
        fiberCloud
        (
            const fvMesh& mesh,
            const word& cloudName = defaultName,
            const bool readFields = true
        );

        //- No copy construct
        fiberCloud(const fiberCloud&) = delete;

        //- No copy assignment
        void operator=(const fiberCloud&) = delete;


    // Member Functions

        const fvMesh& mesh() const
        {
            return mesh_;
        }

        //- Add one segment at its centre, locating its cell (false if the
        //  centre lies outside the mesh)
        bool addSegment
        (
            const point& centre,
            const label fiberId,
            const label segmentIndex,
            const vector& direction,
            const scalar length,
            const scalar diameter
        );

        //- Number of distinct fibers (over all processors)
        label nFibers() const;

        //- Total axis length of all segments (over all processors) [m]
        scalar totalLength() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
