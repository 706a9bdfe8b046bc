/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::bendingModels::noBending

Description
    No hinge moments (keyword "none"): active() is false and the stepper
    assembles no bending terms. A chain of more than one segment then
    has free hinges.

Usage
    \verbatim
    bending
    {
        model       none;
    }
    \endverbatim

SourceFiles
    noBending.C

\*---------------------------------------------------------------------------*/

#ifndef bendingModels_noBending_H
#define bendingModels_noBending_H

#include "bendingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bendingModels
{

/*---------------------------------------------------------------------------*\
                          Class noBending Declaration
\*---------------------------------------------------------------------------*/

class noBending
:
    public bendingModel
{
public:

    //- Runtime type information
    TypeName("none");


    //- Construct from the "bending" dictionary
    explicit noBending(const dictionary& dict);


    bool active() const override
    {
        return false;
    }

    bool implicit() const override
    {
        return false;
    }

    const fiberCore::HingeLaw* law() const override
    {
        return nullptr;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bendingModels
} // End namespace Foam

#endif

// ************************************************************************* //
