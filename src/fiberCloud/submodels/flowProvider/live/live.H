/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::flowProviderModels::live

Description
    The running solver's own fields, for the fiberCloud function object
    inside a transient solver (pimpleFoam, interFoam, ...): U of the
    solver's mesh and its transport model, looked up in the mesh's
    registry at every new time step (the time index changed):
    Omega = fvc::curl(U)/2 and
    - interFoam's "transportProperties" incompressibleTwoPhaseMixture:
      eta = mu = alpha rho1 nu1 + (1 - alpha) rho2 nu2 (the material rho
      is not used);
    - a singlePhaseTransportModel (pimpleFoam, pisoFoam): eta = rho nu.
    Two phases: the matrix fraction (matrixFraction, for the cloud's
    gas-phase count at write times) is the mixture's alpha1, the solver's
    alpha.<phase1> of the current time; fibers in the gas (alpha1 < 0.5)
    move as tracers of it (docs/model.md "Fibers in the gas phase").

    Two time levels: the solver step from t_old = t - deltaT to t left
    the fields of t (new level) and U.oldTime() (old level); at fiber
    time s the flow is linear in time between them,
        f(s) = (1 - w) f(t_old) + w f(t),   w = (s - t_old)/deltaT,
    for u, Omega and eta. The explicit integrators sample the start of
    their step, s = t_old (w = 0: the old level alone, no lag); the
    sub-steps of a sub-cycled step sample their own start times. The new
    level of one step is the old level of the next (own copies of U,
    Omega, eta: one interpolation set-up per step); at the first step
    (and after a step without samples) the old level is made from
    U.oldTime() and, as the transport model stores no old viscosity,
    the eta kept from the previous time index (made at construction),
    else eta of the current time. Outside a solver (fiberFoam) there is
    no U to find: the model stops and names frozen and timeSeries. The
    solver's U and eta at construction must be finite (a FatalIOError
    names the field and the first bad cell).

Usage
    \verbatim
    flowProvider
    {
        model       live;
        liveCoeffs
        {
            U             U;            // optional
            interpolation cellPoint;    // optional: cellCentreGradient
        }
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        U        | name of the solver's velocity field  | no       | U
        interpolation | cellPoint or cellCentreGradient | no       | cellPoint
    \endtable

SourceFiles
    live.C

\*---------------------------------------------------------------------------*/

#ifndef flowProviderModels_live_H
#define flowProviderModels_live_H

#include "sampledFlowProvider.H"
#include "interpolationModel.H"
#include "matrixFractionField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{

/*---------------------------------------------------------------------------*\
                            Class live Declaration
\*---------------------------------------------------------------------------*/

class live
:
    public sampledFlowProvider
{
    // Private data

        //- Name of the solver's velocity field
        const word UName_;

        //- One time level: own copies of the fields and their
        //  interpolation
        struct level
        {
            autoPtr<volVectorField> U;
            autoPtr<volVectorField> Omega;
            autoPtr<volScalarField> eta;
            autoPtr<interpolationModel> interp;
            label timeIndex = -1;
        };

        //- The start (old) and end (new) of the solver's last step
        mutable level old_;
        mutable level new_;

        //- eta of the time index etaIndex_ (the previous step's, for the
        //  old level of a first step)
        mutable autoPtr<volScalarField> etaPrev_;
        mutable label etaIndex_;

        //- The eta range was logged (at the first step)
        mutable bool reported_;

        //- The interpolation is cellPoint (else cellCentreGradient)
        bool cellPoint_;

        //- alpha1 at the start (old) and end (new) of the solver's last
        //  step, at points (two phases; made on first use)
        mutable autoPtr<matrixFractionField> alphaOld_;
        mutable autoPtr<matrixFractionField> alphaNew_;


    // Private Member Functions

        //- eta of the solver's current state (io names it)
        tmp<volScalarField> currentEta(const IOobject& io) const;

        //- Fill lev from U and eta at time index ti (Omega = curl(U)/2)
        void makeLevel
        (
            level& lev,
            const volVectorField& U,
            const volScalarField& eta,
            const label ti
        ) const;

        //- Remake the levels at a new time step
        void update() const;

        //- Remake the alpha1 levels at a new time step (two phases)
        void updateAlpha() const;


public:

    //- Runtime type information
    TypeName("live");


    //- Construct from the "flowProvider" dictionary
    live(const dictionary& dict, const fvMesh& mesh, const scalar rho);


    //- Destructor
    virtual ~live();


    // Member Functions

        void sample
        (
            const fiberCore::Vector3* x,
            int n,
            double t,
            fiberCore::FlowSample* out
        ) const override;

        //- Two phases: the solver has interFoam's mixture
        //  (incompressibleTwoPhaseMixture "transportProperties")
        bool twoPhase() const override;

        //- Name of the mixture's alpha1 (two phases; else empty)
        word matrixFractionName() const override;

        //- alpha1 of the solver's mixture (the solver's current alpha
        //  field) in cell celli (two phases; else 1)
        scalar matrixFraction(const label celli) const override;

        //- alpha1 at x at fiber time t, linear in time between the
        //  solver's alpha1.oldTime() and alpha1, each interpolated as the
        //  flow (two phases; else 1)
        scalar matrixFractionAt
        (
            const point& x,
            const label celli,
            const scalar t,
            vector& gradAlpha
        ) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace flowProviderModels
} // End namespace Foam

#endif

// ************************************************************************* //
