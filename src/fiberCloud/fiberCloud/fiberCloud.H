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

    Constructed with dynamics, it reads constant/<cloudName>Properties
    (the material block and the sub-models), the restart state
    (fiberCloudState) and starts the models on the fibers it holds; then
    evolve() advances the fibers by one time step of the case, in
    nSubCycles fiber steps, each (fiberStep) in this order:
      1. gather (fiberChainMap): the particles into the core's chains;
      2. contacts (fiberContactManager, contact model active): the split
         families that have separated end, then the contact model's pair
         loads and the wall model's loads over the Verlet list;
      3. step: per fiber, the flow provider is seeded with the cells of
         the fiber's segments and samples the flow at the hydrodynamic
         model's points; the integrator model's scheme advances the fiber
         in place (fiberCore::FiberStepper with the bending model's hinge
         law); a failed solve or a non-finite state stops the run
         (FatalError naming the fiber, the time and the suspect parameter);
      4. breakage: the breakage model cuts fibers; the pieces get new
         unique ids and join their pre-split fiber's contact family;
      5. scatter (fiberChainMap): the particles to the new segments; the
         fibers that left through outlets are removed and counted.
    After the case step: the clock advances, the orientation records
    (fiberOrientationRecords) and the progress line (fiberProgressLog)
    are written when due.

    Restart: every field and counter the step depends on is written (the
    particle fields v, w, vHist, wHist, hasHistory, family, familyIndex,
    status and fiberCloudState); the flow is sampled at the cloud's clock,
    so a restart from a binary write reproduces the uninterrupted run bit
    for bit, in steady and unsteady flows. In parallel each processor
    solves the fibers its cells hold (fiberParallel.H, docs/parallel.md).

Usage
    constant/fiberCloudProperties:
    \verbatim
    material
    {
        rho         1000;       // matrix density [kg/m^3]: eta = rho nu
        E           1e12;       // Young's modulus [Pa]
        sigmaU      1e9;        // ultimate strength [Pa]
    }
    hydrodynamics   { model beadChain; }
    flowProvider
    {
        model       frozen;
        frozenCoeffs { case "../couette"; time latestTime; }
    }
    integrator
    {
        model       adamsBashforth2;
        adamsBashforth2Coeffs { solver block; residualTol 1e-10; }
    }
    bending
    {
        model       linearHinge;
        linearHingeCoeffs { implicit true; }
    }
    contact                     // optional: none | excludedVolume
    {
        model       excludedVolume;
        excludedVolumeCoeffs { nu 1; shearRateRef 1; }
    }
    friction { model coulomb; coulombCoeffs { mu 0.3; } }   // optional
    wall     { model wallPlanes; }                          // optional
    breakage                    // optional: none | criticalAngle
    {
        model       criticalAngle;
        criticalAngleCoeffs { breakagePeriod 1; }
    }
    freeSurface { model alphaProjection; }  // optional, two phases only
    logInterval         100;    // progress line every 100 steps
    orientationInterval 10;     // postProcessing/<cloudName>/<startTime>/orientations.dat
    eulerianFields (fiberA fiberVolumeFraction);    // at write times
    \endverbatim

    \table
        Property      | Description                          | Required | Default
        material/rho  | matrix density [kg/m^3]              | yes      |
        material/E    | Young's modulus [Pa]                 | yes      |
        material/sigmaU | ultimate strength [Pa]             | yes      |
        hydrodynamics | hydrodynamicsModel (beadChain slenderBody) | yes |
        flowProvider  | flowProviderModel (analytic frozen timeSeries live) | yes |
        flowProvider/\<model\>Coeffs/interpolation | interpolationModel (cellPoint cellCentreGradient) | no | cellPoint
        integrator    | integratorModel (euler adamsBashforth2 bdf2) | yes   |
        bending       | bendingModel (none linearHinge)      | yes      |
        contact       | contactModel (none excludedVolume)   | no       | none
        friction      | frictionModel (none coulomb)         | no       | none
        wall          | wallModel (none wallPlanes wallPatches) | no    | none
        breakage      | breakageModel (none criticalAngle)   | no       | none
        freeSurface   | freeSurfaceModel (none alphaProjection) | no    | none
        logInterval   | steps between progress lines         | no       | 100
        orientationInterval | steps between orientation records (0: off) | no | 0
        eulerianFields | fields written at write times (fiberEulerianFields) | no | ()
        profile       | per-phase CPU times with each progress line | no | false
    \endtable
    The diameter d is per segment (the particle field); the segments of
    one fiber must share it.

    Code:
    \verbatim
    fiberCloud cloud(mesh);                 // reads lagrangian/fiberCloud
    fiberCloud cloud(mesh, "fibers", false);// empty cloud named "fibers"
    cloud.addSegment(centre, fiberId, segI, p, l, d);
    fiberCloud cloud(mesh, fiberCloud::defaultName, true, true); // dynamics
    cloud.evolve();                         // one time step
    \endverbatim

    Class map (each in its own file here): fiberChainMap (particles <->
    chains), fiberContactManager (neighbour list, families, loads),
    fiberCloudState (clock and restart counters), fiberProgressLog,
    fiberOrientationRecords, fiberProfile; the physics is the sub-models'
    (submodels/<concern>/), the numerics the core's (src/fiberCore).

SourceFiles
    fiberCloud.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCloud_H
#define fiberCloud_H

#include "Cloud.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "fiberSegment.H"
#include "fiberProfile.H"
#include "fiberCloudState.H"
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace fiberCore
{
    class FiberStepper;
    struct SolveStatus;
}

namespace Foam
{

class hydrodynamicsModel;
class flowProviderModel;
class integratorModel;
class bendingModel;
class contactModel;
class frictionModel;
class wallModel;
class breakageModel;
class freeSurfaceModel;
class fiberChainMap;
class fiberContactManager;
class fiberProgressLog;
class fiberOrientationRecords;
class fiberStepGuard;
class fiberTimeStepControl;
class fiberCrossingRecords;
class fiberBreakageRecords;

/*---------------------------------------------------------------------------*\
                         Class fiberCloud Declaration
\*---------------------------------------------------------------------------*/

class fiberCloud
:
    public Cloud<fiberSegment>
{
    // Private data

        const fvMesh& mesh_;

        //- constant/<cloudName>Properties (dynamics only)
        autoPtr<IOdictionary> properties_;

        //- Material: matrix density [kg/m^3], E [Pa], sigmaU [Pa]
        scalar rho_;
        scalar E_;
        scalar sigmaU_;

        //- Sub-models
        autoPtr<hydrodynamicsModel> hydrodynamics_;
        autoPtr<flowProviderModel> flowProvider_;
        autoPtr<integratorModel> integrator_;
        autoPtr<bendingModel> bending_;
        autoPtr<contactModel> contact_;
        autoPtr<frictionModel> friction_;
        autoPtr<wallModel> wall_;
        autoPtr<breakageModel> breakage_;
        autoPtr<freeSurfaceModel> freeSurface_;

        //- The core stepper
        std::unique_ptr<fiberCore::FiberStepper> stepper_;

        //- Clock and restart counters
        fiberCloudState state_;

        //- Particles <-> chains, contacts, records (dynamics only)
        std::unique_ptr<fiberChainMap> map_;
        std::unique_ptr<fiberContactManager> contacts_;
        std::unique_ptr<fiberProgressLog> log_;
        std::unique_ptr<fiberOrientationRecords> orientations_;
        std::unique_ptr<fiberStepGuard> guard_;
        std::unique_ptr<fiberTimeStepControl> dtControl_;

        //- Total length at the start of this run and the length that left
        //  through outlets since [m] (the guard's length invariant)
        scalar lengthStart_;
        scalar lengthOut_;

        //- The accuracy preset's strain per step (0: no preset)
        scalar presetStrain_;
        std::unique_ptr<fiberCrossingRecords> crossings_;

        //- The fibers seen parked beyond a boundary that is no outlet in
        //  this run (warned once, at the first)
        labelHashSet everParked_;
        std::unique_ptr<fiberBreakageRecords> breakageRecords_;

        //- Fibers and segments of the last step
        label nFibersNow_;
        label nSegmentsNow_;

        //- Per-phase CPU timers (switch profile, default off)
        fiberProfile profile_;

        //- dataPath persistent (default): the FiberSet persists across
        //  steps and the particles are synchronised on demand; particles:
        //  every step gathers and tracks every particle
        bool persistent_;

        //- Eulerian fields written at write times (keyword eulerianFields,
        //  see fiberEulerianFields; empty: none)
        wordList eulerianFields_;

        //- Segments in the gas phase were warned about (reportGasPhase)
        mutable bool gasWarned_;

        //- Free-surface rule: fibers projected back into the matrix since
        //  the last write and the largest displacement [m]
        mutable label nProjected_;
        mutable scalar maxProjection_;


    // Private Member Functions

        //- Read the properties and construct the sub-models
        void readProperties();

        //- The material block: rho, E, sigmaU
        void readMaterial(const dictionary& mat);

        //- accuracy fast | balanced | accurate: the preset's defaults put
        //  into the dictionary where the user gave no keyword
        void applyAccuracyPreset(dictionary& dict);

        //- Warn when deltaT exceeds the preset's strain per step
        void checkPresetStep() const;

        //- The core's stepper with the integrator's and bending's
        //  settings, in the planar mode on a 2-D mesh
        void makeStepper();

        //- Warn about the keywords of the properties that no model reads
        void warnUnknownKeywords(const dictionary& dict) const;

        //- Gather the fibers once and start the models on them
        void start();

        //- One fiber step from t0 by dt: gather, contacts, step,
        //  breakage, scatter
        void fiberStep(const scalar t0, const scalar dt);

        //- The contact and wall loads of the current geometry
        void contactLoads(const scalar dt);

        //- The flow's viscosity on the fibers at the start: the contact
        //  law's reference (unless the law has its own), with a warning
        //  when the law's own is far from it
        void contactViscosity();

        //- Advance the fibers from t0 by dt, each sampling the flow
        void step(const scalar t0, const scalar dt);

        //- Stop on a failed step of fiber f
        void stopOnFailure
        (
            const int f,
            const fiberCore::SolveStatus& st,
            const scalar t0,
            const scalar dt
        ) const;

        //- Cut the fibers the breakage model breaks (at the end of a step
        //  that ends at time t: the breakage event log)
        void breakFibers(const scalar t);

        //- After a case step: orientation records and the progress line
        void report(const label nSub, const label removedBefore);

        //- At a write time, two phases: count the moving segments whose
        //  cell has matrix fraction alpha1 < 0.5 (the gas); the first time
        //  there are any a warning, after that a count in the log
        //  (docs/model.md "Fibers in the gas phase")
        void reportGasPhase() const;

        //- At a write time, free-surface rule active: every segment centre
        //  still in the flow has alpha1 >= 0.5 (interpolated at the
        //  cloud's time), else stop; log the lowest and the projections
        //  since the last write (docs/model.md "Fibers at a free surface")
        void checkFreeSurface() const;


public:

    //- The default cloud name
    static const word defaultName;

    //- The per-segment status codes (field "status")
    enum segmentStatus : label
    {
        statusActive = 0,       //!< at its centre, free
        statusInFamily = 1,     //!< born from a split, sibling excluded
        statusOutlet = 2,       //!< centre beyond an outlet (outletPatches)
        statusBeyondWall = 3    //!< centre beyond another boundary
    };


    // Constructors

        //- Construct from mesh, reading the cloud if readFields, and
        //  reading constant/<cloudName>Properties if dynamics
        fiberCloud
        (
            const fvMesh& mesh,
            const word& cloudName = defaultName,
            const bool readFields = true,
            const bool dynamics = false
        );

        //- No copy construct
        fiberCloud(const fiberCloud&) = delete;

        //- No copy assignment
        void operator=(const fiberCloud&) = delete;


    //- Destructor
    virtual ~fiberCloud();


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

        //- Advance the fibers by one time step of the case, deltaT, from
        //  the cloud's clock (= time - deltaT to rounding) to the current
        //  time (call after the time increment), in nSubCycles equal
        //  fiber steps, each sampling the flow at its own start time
        void evolve(const label nSubCycles = 1);

        //- The cloud's clock [s] (the exact time of the fibers)
        scalar clock() const
        {
            return state_.time();
        }

        //- The clock and the last deltaT were read from fiberCloudState
        bool restored() const
        {
            return state_.restored();
        }

        //- The case's deltaT of the last step (or the restart state's)
        scalar lastDeltaT() const
        {
            return state_.lastDeltaT();
        }

        //- Adaptive time stepping (fiberFoam, controlDict adjustTimeStep):
        //  turn the measures on; the next deltaT after the last step, at
        //  most dtMax and half the guard's explicit limits
        void adjustTimeStep();
        scalar nextDeltaT(const scalar dtMax);

        //- The final lines (dynamics only): fibers left per outlet, fibers
        //  parked beyond boundaries that are no outlets
        void writeSummary();

        //- Write the particle fields and, with dynamics, the restart
        //  state uniform/lagrangian/<cloudName>/fiberCloudState
        virtual void writeFields() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
