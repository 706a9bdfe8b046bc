/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::integratorModels::bdf2

Description
    Iterated, variable-step BDF2 on every rate (flow-driven motion and
    bending alike), the rates taken at the new state (flow sampled at the
    moved points, exact hinge moments there); second order also in the
    bending dynamics of flexible fibers, A- and L-stable (no explicit
    limit). Each iteration is one flow sampling, assembly and chain solve
    with the linearised bending as iteration matrix; 1-3 per step where
    the shape changes smoothly, more in an unresolved large-amplitude
    transient (docs/core-chain.md "Time integration"). A fiber's first
    step (and the first after a split) is backward Euler. A step that
    does not converge in maxIterations stops the run with the message.
    Contact and friction loads enter as given at the start of the step
    (first order in them). The bending model's implicit switch is not
    used: the moments are always at the new state.

Usage
    \verbatim
    integrator
    {
        model       bdf2;
        bdf2Coeffs                      // optional
        {
            tolerance       1e-10;      // [rad], change between iterates
            maxIterations   50;
        }
    }
    \endverbatim

    \table
        Property      | Description                          | Required | Default
        model         | bdf2                                 | yes      |
        tolerance     | largest change dt|dw_i|, dt|dv_i|/l_i between two iterates [rad] | no | 1e-10
        maxIterations | iterations (solves) allowed per step | no       | 50
    \endtable

SourceFiles
    bdf2.C

\*---------------------------------------------------------------------------*/

#ifndef integratorModels_bdf2_H
#define integratorModels_bdf2_H

#include "integratorModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace integratorModels
{

/*---------------------------------------------------------------------------*\
                          Class bdf2 Declaration
\*---------------------------------------------------------------------------*/

class bdf2
:
    public integratorModel
{
    //- The core's scheme
    const fiberCore::BDF2Integrator scheme_;

    //- tolerance and maxIterations from bdf2Coeffs (checked)
    static fiberCore::BDF2Integrator read(const dictionary& coeffs);


public:

    //- Runtime type information
    TypeName("bdf2");


    //- Construct from the "integrator" dictionary
    explicit bdf2(const dictionary& dict);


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
