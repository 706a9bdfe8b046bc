/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::integratorModels::adamsBashforth2

Description
    Adams-Bashforth 2 on the rates, r_eff = 3/2 r^n - 1/2 r^{n-1}
    (second order; a fiber's first step is Euler). With implicit bending
    the core runs it as IMEX: AB2 for the flow, backward Euler for the
    hinge moments.

Usage
    \verbatim
    integrator
    {
        model       adamsBashforth2;
    }
    \endverbatim

    \table
        Property | Description        | Required | Default
        model    | adamsBashforth2  | yes      |
    \endtable

SourceFiles
    adamsBashforth2.C

\*---------------------------------------------------------------------------*/

#ifndef integratorModels_adamsBashforth2_H
#define integratorModels_adamsBashforth2_H

#include "integratorModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace integratorModels
{

/*---------------------------------------------------------------------------*\
                          Class adamsBashforth2 Declaration
\*---------------------------------------------------------------------------*/

class adamsBashforth2
:
    public integratorModel
{
    //- The core's scheme
    const fiberCore::AdamsBashforth2Integrator scheme_;


public:

    //- Runtime type information
    TypeName("adamsBashforth2");


    //- Construct from the "integrator" dictionary
    explicit adamsBashforth2(const dictionary& dict);


    const fiberCore::TimeIntegrator& core() const override
    {
        return scheme_;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace integratorModels
} // End namespace Foam

#endif

// ************************************************************************* //
