/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::bendingModels::linearHinge

Description
    Linear hinge springs (MODEL.md "Bending", fiberCore::HingeBending):
    |M_i| = E I theta/l_h, I = pi d^4/64, l_h the mean length of the two
    segments; E from the material block, d from the segments. Implicit:
    the moments at t + dt, linearised in the angular velocities, enter the
    chain solve (stable for stiff fibers at the flow's time step);
    explicit: the stable step is limited by the stiffness
    (docs/core-chain.md).

Usage
    \verbatim
    bending
    {
        model       linearHinge;
        linearHingeCoeffs
        {
            implicit    true;
        }
    }
    \endverbatim

    \table
        Property | Description                    | Required | Default
        implicit | linearise M into the solve     | no       | true
    \endtable

SourceFiles
    linearHinge.C

\*---------------------------------------------------------------------------*/

#ifndef bendingModels_linearHinge_H
#define bendingModels_linearHinge_H

#include "bendingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bendingModels
{

/*---------------------------------------------------------------------------*\
                         Class linearHinge Declaration
\*---------------------------------------------------------------------------*/

class linearHinge
:
    public bendingModel
{
    //- Linearise the moments into the chain solve
    const bool implicit_;


public:

    //- Runtime type information
    TypeName("linearHinge");


    //- Construct from the "bending" dictionary
    explicit linearHinge(const dictionary& dict);


    bool implicit() const override
    {
        return implicit_;
    }

    //- k_h = (E I/l_h) theta/sin theta (the core's LinearHinge)
    const fiberCore::HingeLaw* law() const override
    {
        return &fiberCore::LinearHinge::instance();
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bendingModels
} // End namespace Foam

#endif

// ************************************************************************* //
