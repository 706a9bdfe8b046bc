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

    Inside interFoam the fibers belong in the first phase of
    "phases (...)" (the melt, alpha1 = alpha.<phase1>). Fibers in the
    second phase (alpha1 < 0.5, the gas) move as tracers of the gas
    velocity, with no gravity and no inertia: at each write the cloud
    counts their segments, warns the first time there are any and logs
    the count after that (docs/model.md "Fibers in the gas phase").

    The fiber step is the solver's step, or sub-cycled: nSubCycles equal
    fiber steps per solver step (at least; more where deltaT/nSubCycles
    exceeds maxFiberDeltaT), each sampling the live flow at its own start
    time, linear in time between the solver's old and new fields (see
    flowProviderModels::live).

    Restart: the cloud's state (uniform/lagrangian/<cloud>/fiberCloudState)
    holds its clock and the last deltaT with 17 digits. With restoreTime
    (default) the function object puts them back into the solver's Time
    at construction, before the first step: the time value is the time
    name read back otherwise (timePrecision digits) and, with
    adjustTimeStep, deltaT uniform/time's (writePrecision digits), so that
    time-dependent boundary conditions and the adjusted steps of the
    restarted solver differ from the uninterrupted run. Not restored:
    deltaT0 of the first step (backward ddt; write with writePrecision
    17 for it).

    A steady solver (simpleFoam: ddtSchemes default steadyState) has no
    time to advance fibers in: construction stops with a FatalIOError that
    names fiberFoam with flowProvider frozen on the converged result.
    In a parallel run each processor solves the fibers that lie wholly in
    its cells (fiberParallel.H, docs/parallel.md); a fiber on several
    processors, contacts or crossing planes stop the construction with a
    FatalIOError, a fiber reaching a processor boundary stops the run with
    a FatalError naming it. A start time without fibers gives a warning
    (the solver runs on).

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
            nSubCycles  1;              // optional: fiber steps per step
            maxFiberDeltaT 1e-3;        // optional: more sub-steps if needed
            restoreTime true;           // optional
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
        nSubCycles | fiber steps per solver step (>= 1)  | no       | 1
        maxFiberDeltaT | largest fiber step [s] (> 0)    | no       | none
        restoreTime | solver's time from the cloud's clock at a restart | no | true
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

        //- Fiber steps per solver step (at least)
        label nSubCycles_;

        //- Largest fiber step [s] (GREAT: none)
        scalar maxDeltaT_;


    // Private Member Functions

        //- Stop (FatalIOError) in a steady solver (ddtSchemes default or
        //  ddt(U) steadyState)
        void checkTransient
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        ) const;

        //- Stop (FatalIOError) unless the flowProvider of
        //  constant/<cloudName>Properties is live
        void checkLiveProvider(const word& name, const word& cloudName) const;

        //- A restart: the solver's time (and with adjustTimeStep its
        //  deltaT) from the cloud's clock
        void restoreSolverTime(const word& name, const Time& runTime);

        //- Warn when the cloud has no fibers (the solver runs on)
        void warnIfNoFibers
        (
            const word& name,
            const Time& runTime,
            const word& cloudName
        ) const;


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
