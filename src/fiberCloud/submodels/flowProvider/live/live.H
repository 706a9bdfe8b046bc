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
    The fields of the end of the solver step are used for the whole fiber
    step (a one-step lag in a flow that changes in time: the explicit
    integrators evaluate the flow at the step's start). Outside a solver (fiberFoam) there is no U to find: the model
    stops and names frozen and timeSeries.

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

        //- The interpolation model (rebound at each new time step)
        mutable autoPtr<interpolationModel> interp_;


        //- Omega and eta of the current step
        mutable autoPtr<volVectorField> Omega_;
        mutable autoPtr<volScalarField> eta_;

        //- Time index the fields were made at
        mutable label timeIndex_;

        //- The eta range was logged (at the first step)
        mutable bool reported_;


    // Private Member Functions

        //- Remake Omega, eta and the interpolation at a new time step
        void update() const;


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
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace flowProviderModels
} // End namespace Foam

#endif

// ************************************************************************* //
