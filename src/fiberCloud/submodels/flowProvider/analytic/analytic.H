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
        squeeze         | (-x hdot/h, 0, z hdot/h) | h0, closingSpeed, startTime 0, precompress false
    \endtable

    squeeze is the compression-molding flow of dissertation 4.2 (eq. 40):
    mould walls at z = +-h(t)/2 closing at a constant speed,
    h(t) = h0 - closingSpeed (t - startTime), hdot = -closingSpeed < 0;
    the charge is held in y and fills the mould in x. precompress true
    selects eq. 39, u = (0, 0, z hdot/h): not solenoidal, the
    dissertation's tool to densify a loose cluster before the molding
    (tutorials/compressionMolding). The gap must stay open: the run must
    end before time startTime + h0/closingSpeed.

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
        flow      | simpleShear planarExtension uniform rigidRotation squeeze | yes |
        nu        | kinematic viscosity [m^2/s], > 0   | yes      |
        shearRate | simpleShear: gdot [1/s]            | yes      |
        rate      | planarExtension: rate [1/s]        | yes      |
        U         | uniform: velocity [m/s]            | yes      |
        Omega     | rigidRotation: angular velocity [1/s] | yes   |
        origin    | rigidRotation: centre [m]          | no       | (0 0 0)
        h0        | squeeze: gap at startTime [m], > 0 | yes      |
        closingSpeed | squeeze: -dh/dt [m/s], > 0      | yes      |
        startTime | squeeze: time at which h = h0 [s]  | no       | 0
        precompress | squeeze: eq. 39 instead of eq. 40 | no      | false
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

        //- Read the squeeze flow's parameters and make flow_
        void selectSqueeze(const scalar eta);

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
    ) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace flowProviderModels
} // End namespace Foam

#endif

// ************************************************************************* //
