/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::flowProviderModels::analytic

Description
    One of the core's analytic linear flows (fiberCore AnalyticFlows.H,
    MODEL.md "Hydrodynamics") in the case's coordinates, with a constant
    kinematic viscosity nu (eta = rho nu). The mesh only holds the
    particles: the flow is not interpolated.

    Flows and their coefficients:
    \table
        flow            | Velocity                 | Coefficients
        simpleShear     | (gdot y, 0, 0)           | shearRate
        planarExtension | (rate x, -rate y, 0)     | rate
        uniform         | U                        | U
        rigidRotation   | Omega x (x - origin)     | Omega, origin (0 0 0)
    \endtable

Usage
    \verbatim
    flowProvider
    {
        model       analytic;
        analyticCoeffs
        {
            flow        simpleShear;
            shearRate   1;          // [1/s]
            nu          1;          // [m^2/s]
        }
    }
    \endverbatim

    \table
        Property  | Description                        | Required | Default
        flow      | simpleShear planarExtension uniform rigidRotation | yes |
        nu        | kinematic viscosity [m^2/s], > 0   | yes      |
        shearRate | simpleShear: gdot [1/s]            | yes      |
        rate      | planarExtension: rate [1/s]        | yes      |
        U         | uniform: velocity [m/s]            | yes      |
        Omega     | rigidRotation: angular velocity [1/s] | yes   |
        origin    | rigidRotation: centre [m]          | no       | (0 0 0)
    \endtable

SourceFiles
    analytic.C

\*---------------------------------------------------------------------------*/

#ifndef flowProviderModels_analytic_H
#define flowProviderModels_analytic_H

#include "flowProviderModel.H"
#include "flow/AnalyticFlows.H"
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{

/*---------------------------------------------------------------------------*\
                          Class analytic Declaration
\*---------------------------------------------------------------------------*/

class analytic
:
    public flowProviderModel
{
    // Private data

        //- The core flow
        std::unique_ptr<fiberCore::LinearFlow> flow_;


    // Private Member Functions

        //- The keyword key of flow's own parameter; stops (FatalIOError,
        //  saying what it is) when it is missing
        word requiredKey
        (
            const word& flow,
            const word& key,
            const char* what
        ) const;

        //- Read flow's parameters and make flow_ (viscosity eta)
        void selectFlow(const word& flow, const scalar eta);


public:

    //- Runtime type information
    TypeName("analytic");


    //- Construct from the "flowProvider" dictionary
    analytic(const dictionary& dict, const fvMesh& mesh, const scalar rho);


    void sample
    (
        const fiberCore::Vector3* x,
        int n,
        double t,
        fiberCore::FlowSample* out
    ) const override
    {
        flow_->sample(x, n, t, out);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace flowProviderModels
} // End namespace Foam

#endif

// ************************************************************************* //
