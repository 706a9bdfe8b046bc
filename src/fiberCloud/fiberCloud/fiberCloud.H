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
         roundoff the particle positions carry. The AB2 history is kept
         in memory across steps (a restart starts with one Euler step);
      2. step: per fiber, the flow provider is seeded with the cell of the
         fiber's first segment and fiberCore::FiberStepper advances it;
         a failed solve or a non-finite state stops the run
         (FatalError naming the fiber, the time and the suspect
         parameter);
      3. scatter: each particle is tracked to its segment's new centre
         (particle::track through the internal faces; a segment that
         stops on a boundary face short of its centre is relocated by an
         octree search, shifted back into the mesh across a translational
         cyclic pair when it left through one: see periodicShifts.H) and
         takes its new direction. The chains stay unwrapped: a fiber
         across a periodic boundary keeps its continuous hinges, its
         particles lie on both sides.
    Not yet in this build: contact, wall interaction, breakage, parallel
    runs (fiberFoam is serial).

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
    logInterval         100;    // progress line every 100 steps
    orientationInterval 10;     // postProcessing/<cloudName>/<startTime>/orientations.dat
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
        logInterval   | steps between progress lines         | no       | 100
        orientationInterval | steps between orientation records (0: off) | no | 0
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

        //- The core stepper
        std::unique_ptr<fiberCore::FiberStepper> stepper_;

        //- The fibers of the last gather (with their AB2 history)
        std::unique_ptr<fiberCore::FiberSet> fibers_;

        //- The particles of each fiber of fibers_, in segment order
        std::vector<std::vector<fiberSegment*>> chains_;

        //- Steps between progress lines and orientation records
        label logInterval_;
        label orientationInterval_;

        //- Steps taken by evolve()
        label nSteps_;

        //- Wall clock at the last progress line
        std::chrono::steady_clock::time_point lastLog_;

        //- Orientation records (master only)
        autoPtr<OFstream> orientationFile_;

        //- Translations of the mesh's periodic (cyclic) patch pairs
        List<vector> shifts_;


    // Private Member Functions

        //- Read the properties and construct the sub-models
        void readProperties();

        //- Group the particles into fibers_ and chains_
        void gather();

        //- Advance fibers_ from t0 by dt
        void step(const scalar t0, const scalar dt);

        //- Move the particles to the new segment centres and directions
        void scatter(const scalar t);

        //- Largest hinge angle of all fibers [rad]
        scalar maxHingeAngle() const;

        //- Append one record per fiber at time t to the orientation file
        void writeOrientations(const scalar t);


public:

    //- The default cloud name
    static const word defaultName;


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

        //- Advance the fibers by one time step: from time - deltaT to
        //  the current time (call after the time increment)
        void evolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
