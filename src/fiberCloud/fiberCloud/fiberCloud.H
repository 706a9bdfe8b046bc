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
    (the material block and the sub-models) and evolve() advances the
    fibers by one time step of the case:
      1. gather: the segments are grouped by fiberId and ordered by
         segmentIndex into a fiberCore::FiberSet; a fiber's first hinge is
         x_0 = c_0 - (l_0/2) p_0, the others are rebuilt from it
         (x_{i+1} = x_i + l_i p_i), so the chain is consistent whatever
         roundoff the particle positions carry (a segment parked on a
         boundary face, status >= 2, is skipped: the first hinge then
         comes from the first segment at its centre). The rates and the
         AB2 history are particle fields (written: a restart continues
         exactly);
      2. contacts (contact model active): fiberCore::VerletList over all
         segments, addContactLoads (+ addWallLoads with the wall model,
         friction with the friction model) into one SegmentLoads;
      3. step: per fiber, the flow provider is seeded with the cell of the
         fiber's first segment and fiberCore::FiberStepper::stepFiber
         advances it in place with the loads; a failed solve or a
         non-finite state stops the run (FatalError naming the fiber, the
         time and the suspect parameter);
      4. breakage (breakage model active): fiberCore::HingeBreakage on the
         steps that are multiples of breakagePeriod (counted from the
         start of the simulation); the pieces get new unique ids and stay
         a contact "family" until their cut ends separate (below);
      5. scatter: each particle is tracked to its segment's new centre
         (particle::track through the internal faces; a segment that
         stops on a boundary face short of its centre is relocated by an
         octree search, mapped back into the mesh across a cyclic pair
         when it left through one: see periodicShifts.H) and takes its new
         direction (rotated with the map across a rotational cyclic). The chains stay unwrapped: a fiber
         across a periodic boundary keeps its continuous hinges, its
         particles lie on both sides. A centre outside the mesh parks the
         particle on the boundary face where it stopped: status 2 beyond a
         "patch" (outlet), 3 beyond any other boundary (a wall the contact
         did not hold; kept). A fiber whose segments are all beyond outlets
         is removed, counted and logged. In a 2-D mesh (empty patches) the
         centres keep their out-of-plane coordinate;
      6. log: every logInterval steps time, fibers, segments, contacts
         (and neighbour-list builds so far), broken hinges, max hinge angle, wall time per step (and
         segment-steps/s), estimated time left.

    Split families: the two new ends of a split touch at the old hinge.
    Both pieces keep the pre-split fiber id as "family" and their segment
    index in it, and the neighbour search sees them as that one fiber, so
    the pair across the cut stays excluded like the hinge neighbours it
    was; the family ends once every cut pair is farther apart than the
    contact cut-off.

    Restart: every field and counter the step depends on is written (the
    particle fields v, w, vHist, wHist, hasHistory, family, familyIndex,
    status and uniform/lagrangian/<cloud>/fiberCloudState: totalSteps,
    nextFiberId, nBroken, nRemoved, lRef, and the cloud's clock time and
    deltaT with 17 digits). The flow is sampled at the cloud's clock, not
    at runTime.value(): after a restart runTime.value() is the time name
    read back (timePrecision digits), the clock is the exact sum of the
    deltaTs of the uninterrupted run; a clock that disagrees with the
    time by more than the name's rounding stops the run. The neighbour
    list is rebuilt on the first step and on the step after every write,
    so a restart from a binary write reproduces the uninterrupted run bit
    for bit, in steady and unsteady flows. Not in
    this build: parallel runs (fiberFoam -parallel stops with a message).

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
    integrator      { model adamsBashforth2; }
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
        flowProvider  | flowProviderModel (analytic frozen)  | yes      |
        integrator    | integratorModel (euler adamsBashforth2) | yes   |
        bending       | bendingModel (none linearHinge)      | yes      |
        contact       | contactModel (none excludedVolume)   | no       | none
        friction      | frictionModel (none coulomb)         | no       | none
        wall          | wallModel (none wallPlanes)          | no       | none
        breakage      | breakageModel (none criticalAngle)   | no       | none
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

SourceFiles
    fiberCloud.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCloud_H
#define fiberCloud_H

#include "Cloud.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "fiberSegment.H"
#include "fiberProfile.H"
#include "periodicShifts.H"
#include <chrono>
#include <memory>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace fiberCore
{
    class FiberSet;
    class FiberStepper;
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

        //- Contact parameters, neighbour list, breakage, loads (in .C)
        struct coreWork;
        std::unique_ptr<coreWork> work_;

        //- The core stepper
        std::unique_ptr<fiberCore::FiberStepper> stepper_;

        //- The fibers of the last gather (with their AB2 history)
        std::unique_ptr<fiberCore::FiberSet> fibers_;

        //- The particle of each segment of fibers_ (global segment order)
        std::vector<fiberSegment*> segs_;

        //- Per segment of fibers_: split family (-1: none) and the index
        //  in it (see updateFamilies)
        std::vector<label> family_;
        std::vector<label> familyIndex_;

        //- Steps between progress lines and orientation records
        label logInterval_;
        label orientationInterval_;

        //- Fiber steps (sub-steps included) and evolve() calls in this run
        label nSteps_;
        label nEvolve_;

        // Restart state (uniform/lagrangian/<cloud>/fiberCloudState)

            //- Steps since the start of the simulation (breakage phase)
            label totalSteps_;

            //- Next unused fiber id
            label nextFiberId_;

            //- Hinges broken and fibers removed at outlets so far
            label nBroken_;
            label nRemoved_;

            //- Reference segment length of the contact defaults [m]
            scalar lRef_;

            //- The cloud's clock: the time the fibers are at [s], advanced
            //  by the case's deltaT as Time::operator++ advances its value
            //  (written with 17 digits: a restart continues at exactly the
            //  times of the uninterrupted run, whatever the time name)
            scalar time_;

            //- The case's deltaT of the last step [s] (17 digits)
            scalar lastDeltaT_;

            //- The clock and deltaT came from fiberCloudState
            bool restored_;

        //- Fiber-pair and wall contacts of the last step
        label nContacts_;
        label nWallContacts_;

        //- Fibers and segments of the last step
        label nFibersNow_;
        label nSegmentsNow_;

        //- Wall clock at the last progress line
        std::chrono::steady_clock::time_point lastLog_;

        //- Per-phase CPU timers (switch profile, default off)
        fiberProfile profile_;

        //- Orientation records (master only)
        autoPtr<OFstream> orientationFile_;

        //- Transforms of the mesh's periodic (cyclic) patch pairs
        List<periodicTransform> shifts_;

        //- Some of them rotate (a rotational cyclic: directions and rates
        //  are rotated with the positions)
        bool rotational_ = false;

        //- Eulerian fields written at write times (keyword eulerianFields,
        //  see fiberEulerianFields; empty: none)
        wordList eulerianFields_;


    // Private Member Functions

        //- Read the properties and construct the sub-models
        void readProperties();

        //- Read the restart state, if the start time has one
        void readState();

        //- Build the contact parameters, neighbour list and breakage
        //  check (first step)
        void startModels();

        //- Group the particles into fibers_ and segs_
        void gather();

        //- End the split families whose cut ends have separated
        void updateFamilies();

        //- Contact and wall loads of the current geometry into work_
        void contactLoads();

        //- Advance fibers_ from t0 by dt
        void step(const scalar t0, const scalar dt);

        //- One fiber step from t0 by dt: gather, contacts, step,
        //  breakage, scatter
        void fiberStep(const scalar t0, const scalar dt);

        //- Stop if the cloud's clock and runTime disagree beyond the
        //  rounding of the time name (where: what was compared)
        void checkClock(const scalar runTimeValue, const char* where) const;

        //- Cut over-critical hinges (breakage model's period)
        void breakFibers();

        //- Move the particles to the new segment centres and directions,
        //  write back ids, rates and status; remove the fibers that left
        //  through outlets
        void scatter(const scalar t);

        //- Largest hinge angle of all fibers [rad]
        scalar maxHingeAngle() const;

        //- Append one record per fiber at time t to the orientation file
        void writeOrientations(const scalar t);


public:

    //- The default cloud name
    static const word defaultName;

    //- The per-segment status codes (field "status")
    enum segmentStatus : label
    {
        statusActive = 0,       //!< at its centre, free
        statusInFamily = 1,     //!< born from a split, sibling excluded
        statusOutlet = 2,       //!< centre beyond an outlet ("patch")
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
            return time_;
        }

        //- The clock and the last deltaT were read from fiberCloudState
        bool restored() const
        {
            return restored_;
        }

        //- The case's deltaT of the last step (or the restart state's)
        scalar lastDeltaT() const
        {
            return lastDeltaT_;
        }

        //- Write the particle fields and, with dynamics, the restart
        //  state uniform/lagrangian/<cloudName>/fiberCloudState
        virtual void writeFields() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
