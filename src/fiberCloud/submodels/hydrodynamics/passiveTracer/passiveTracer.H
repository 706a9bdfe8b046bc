/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::hydrodynamicsModels::passiveTracer

Description
    Particle tracing (dissertation 4.2, the control test of "Fiber matrix
    separation"; docs/model.md "Passive tracer"): no hydrodynamic solve,
    the hinges are advected with the flow as material points and the
    chain follows them, length kept (fiberCore::PassiveTracer). Contact,
    wall and bending loads do not act on a tracer; a contact model other
    than none is warned about at start.

Usage
    \verbatim
    hydrodynamics
    {
        model       passiveTracer;
    }
    \endverbatim

    \table
        Property | Description        | Required | Default
        model    | passiveTracer      | yes      |
    \endtable

SourceFiles
    passiveTracer.C

\*---------------------------------------------------------------------------*/

#ifndef hydrodynamicsModels_passiveTracer_H
#define hydrodynamicsModels_passiveTracer_H

#include "hydrodynamicsModel.H"
#include "hydrodynamics/PassiveTracer.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace hydrodynamicsModels
{

/*---------------------------------------------------------------------------*\
                        Class passiveTracer Declaration
\*---------------------------------------------------------------------------*/

class passiveTracer
:
    public hydrodynamicsModel
{
    //- The core model
    fiberCore::PassiveTracer model_;


public:

    //- Runtime type information
    TypeName("passiveTracer");


    //- Construct from the "hydrodynamics" dictionary
    explicit passiveTracer(const dictionary& dict);


    //- The core model
    const fiberCore::HydrodynamicModel& core() const override
    {
        return model_;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace hydrodynamicsModels
} // End namespace Foam

#endif

// ************************************************************************* //
