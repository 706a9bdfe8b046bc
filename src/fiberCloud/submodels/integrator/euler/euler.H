/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::integratorModels::euler

Description
    Explicit Euler on the rates: r_eff = r^n (first order).

Usage
    \verbatim
    integrator
    {
        model       euler;
    }
    \endverbatim

    \table
        Property | Description        | Required | Default
        model    | euler  | yes      |
    \endtable

SourceFiles
    euler.C

\*---------------------------------------------------------------------------*/

#ifndef integratorModels_euler_H
#define integratorModels_euler_H

#include "integratorModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace integratorModels
{

/*---------------------------------------------------------------------------*\
                          Class euler Declaration
\*---------------------------------------------------------------------------*/

class euler
:
    public integratorModel
{
    //- The core's scheme
    const fiberCore::EulerIntegrator scheme_;


public:

    //- Runtime type information
    TypeName("euler");


    //- Construct from the "integrator" dictionary
    explicit euler(const dictionary& dict);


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
