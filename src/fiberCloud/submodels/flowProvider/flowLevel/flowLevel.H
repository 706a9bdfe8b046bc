/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::flowLevel

Description
    One time level of a separate flow case, for the frozen and timeSeries
    flow providers: the case's own Time (no function objects, no
    libraries) and fvMesh (read once), and at the loaded time U,
    phi = fvc::flux(U), Omega = fvc::curl(U)/2, the dynamic viscosity eta
    and an interpolation model bound to them. load() reads another time
    into the same mesh.

    Checked when read (flowFieldChecks.H), before any arithmetic on them:
    U (a missing file stops with the fields that time has), alpha of the
    first phase (two phases) and the viscosity eta must be finite; a NaN
    or Inf stops the run with a FatalIOError naming the field, its file,
    the count and the first cell.

    The viscosity comes from the case's constant/transportProperties:
    - single phase (singlePhaseTransportModel: Newtonian, BirdCarreau,
      CrossPowerLaw, ...; nu evaluated at the loaded U): eta = rho nu,
      rho the matrix density of the cloud's material block;
    - two phases (an entry "phases (water air)", interFoam's
      incompressibleTwoPhaseMixture with alpha.<phase1> of the loaded
      time): eta = mu = alpha rho1 nu1 + (1 - alpha) rho2 nu2, alpha
      clipped to [0, 1]; the material rho is not used. The mixture (and
      with it alpha1 of the loaded time, alpha1()) is kept with the level:
      the providers answer the matrix fraction from it. Fibers in the
      second phase (alpha1 < 0.5, the gas of an interFoam run) move as
      tracers of the gas velocity, with no gravity and no inertia; the
      cloud warns at write times (docs/model.md "Fibers in the gas
      phase").

SourceFiles
    flowLevel.C

\*---------------------------------------------------------------------------*/

#ifndef flowLevel_H
#define flowLevel_H

#include "Time.H"
#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "singlePhaseTransportModel.H"
#include "incompressibleTwoPhaseMixture.H"
#include "interpolationModel.H"
#include "matrixViscosity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class flowLevel Declaration
\*---------------------------------------------------------------------------*/

class flowLevel
{
    // Private data

        //- The flow case's time and mesh
        autoPtr<Time> time_;
        autoPtr<fvMesh> mesh_;

        //- Name of the velocity field
        const word UName_;

        //- Matrix density [kg/m^3] (single phase)
        const scalar rho_;

        //- The provider's coefficients (the interpolation; messages)
        const dictionary& coeffs_;

        //- Name of the first phase's volume fraction (two phases)
        word alpha1Name_;

        //- The flow case's transportProperties (matrixViscosity)
        dictionary transportDict_;

        //- Fields at the loaded time
        autoPtr<volVectorField> U_;
        autoPtr<surfaceScalarField> phi_;
        autoPtr<singlePhaseTransportModel> transport_;
        autoPtr<incompressibleTwoPhaseMixture> mixture_;
        autoPtr<volVectorField> Omega_;
        autoPtr<volScalarField> eta_;

        //- The interpolation model on those fields
        autoPtr<interpolationModel> interp_;

        //- Two-phase transportProperties (an entry "phases")
        bool twoPhase_;


    // Private Member Functions

        //- Read the mesh (of constant or the current time; stops when the
        //  case has none)
        void readMesh();

        //- Read U of the current time (stops, listing the time's files,
        //  when it is missing)
        void readVelocity();

        //- Stop when U or (two phases) alpha of the first phase is not
        //  finite
        void checkInputFields() const;

        //- phi, the viscosity eta (checked) and Omega from U; bind the
        //  interpolation to them
        void deriveFields();


public:

    // Constructors

        //- Open the case caseDir (the mesh of its first time or
        //  constant), the interpolation selected from coeffs (kept by
        //  reference: it must outlive the level); part: the processor
        //  directory of a decomposed case to read (processorN, its
        //  system and constant dictionaries from the case's own), empty:
        //  the whole case (flowCaseParts.H)
        flowLevel
        (
            const fileName& caseDir,
            const word& UName,
            const scalar rho,
            const dictionary& coeffs,
            const word& part = word::null
        );


    //- Destructor
    ~flowLevel();


    // Member Functions

        //- The case's written times (without constant), in order
        instantList times() const;

        //- The file names in the directory of the current time
        wordList fieldNames() const;

        //- The flow case's Time
        const Time& time() const
        {
            return time_();
        }

        //- Read the fields at time t (one of times())
        void load(const instant& t);

        //- The loaded time's value
        scalar value() const
        {
            return time_->value();
        }

        const fvMesh& mesh() const
        {
            return mesh_();
        }

        const volScalarField& eta() const
        {
            return eta_();
        }

        const interpolationModel& interp() const
        {
            return interp_();
        }

        bool twoPhase() const
        {
            return twoPhase_;
        }

        //- Name of the first phase's volume fraction (two phases, e.g.
        //  alpha.water; single phase: empty)
        const word& alpha1Name() const
        {
            return alpha1Name_;
        }

        //- The first phase's volume fraction at the loaded time, as the
        //  mixture read it (clipped to [0, 1]); two phases only
        const volScalarField& alpha1() const
        {
            return mixture_->alpha1();
        }

        //- The matrix's eta at a uniform shear rate (matrixViscosity.H)
        scalar matrixViscosity(const scalar gdot, word& model) const
        {
            return matrixViscosityAt(transportDict_, rho_, gdot, model);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
