/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::fiberCloudFunctionObject

Description
    Fibers inside an unmodified transient solver (pimpleFoam, pisoFoam,
    interFoam, ...): after each solver time step the cloud advances by
    that step (fiberCloud::evolve, from t - deltaT to t) in the solver's
    live fields (flowProvider live: U, Omega = curl(U)/2, eta = rho nu or
    interFoam's mixture mu). The fibers are read from lagrangian/<cloud>
    of the start time and the cloud from constant/<cloud>Properties of the
    flow case, whose flowProvider must be live. Only the cloud's own files
    are written (lagrangian/<cloud> and uniform/lagrangian at the solver's
    write times, postProcessing/<cloud>/ records): the solver writes its
    fields as usual.

    The function objects of a time step run after the solver has written
    that time, so the cloud is kept out of the solver's write and written
    here, after its step: the files at time t hold the fibers at t.

    A steady solver (simpleFoam: ddtSchemes default steadyState) has no
    time to advance fibers in: construction stops with a FatalIOError that
    names fiberFoam with flowProvider frozen on the converged result.
    Serial runs only (the chains are gathered on one processor).

Usage
    system/controlDict of the flow case:
    \verbatim
    libs        ("libfiberCloud.so");
    functions
    {
        fibers
        {
            type        fiberCloud;
            libs        ("libfiberCloud.so");
            cloud       fiberCloud;     // optional
        }
    }
    \endverbatim
    constant/fiberCloudProperties as for fiberFoam (fiberCloud.H) with
    \verbatim
    flowProvider { model live; liveCoeffs { interpolation cellPoint; } }
    \endverbatim

    \table
        Property | Description                           | Required | Default
        type     | fiberCloud                            | yes      |
        cloud    | the cloud's name                      | no       | fiberCloud
    \endtable

SourceFiles
    fiberCloudFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_fiberCloudFunctionObject_H
#define functionObjects_fiberCloudFunctionObject_H

#include "fvMeshFunctionObject.H"
#include "fiberCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                   Class fiberCloudFunctionObject Declaration
\*---------------------------------------------------------------------------*/

class fiberCloudFunctionObject
:
    public fvMeshFunctionObject
{
    // Private data

        //- The cloud
        autoPtr<fiberCloud> cloud_;


public:

    //- Runtime type information
    TypeName("fiberCloud");


    // Constructors

        //- Construct from the function object dictionary
        fiberCloudFunctionObject
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        //- No copy construct
        fiberCloudFunctionObject(const fiberCloudFunctionObject&) = delete;

        //- No copy assignment
        void operator=(const fiberCloudFunctionObject&) = delete;


    //- Destructor
    virtual ~fiberCloudFunctionObject() = default;


    // Member Functions

        //- Advance the cloud by the solver's last time step
        virtual bool execute();

        //- Write the cloud at the solver's write times
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
