/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::hydrodynamicsModels::beadChain

Description
    The dissertation's bead-chain hydrodynamics (MODEL.md "beadChain"):
    touching beads of radius d/2 along each fiber, Stokes drag and torque
    at each bead (fiberCore::BeadChain). A rigid straight fiber of N beads
    follows Jeffery with T gdot = sqrt(2) pi (N^2 + 3)/sqrt(N^2 + 1).

Usage
    \verbatim
    hydrodynamics
    {
        model       beadChain;
    }
    \endverbatim

    \table
        Property | Description        | Required | Default
        model    | beadChain          | yes      |
    \endtable

SourceFiles
    beadChain.C

\*---------------------------------------------------------------------------*/

#ifndef hydrodynamicsModels_beadChain_H
#define hydrodynamicsModels_beadChain_H

#include "hydrodynamicsModel.H"
#include "hydrodynamics/BeadChain.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace hydrodynamicsModels
{

/*---------------------------------------------------------------------------*\
                          Class beadChain Declaration
\*---------------------------------------------------------------------------*/

class beadChain
:
    public hydrodynamicsModel
{
    //- The core model
    fiberCore::BeadChain model_;


public:

    //- Runtime type information
    TypeName("beadChain");


    //- Construct from the "hydrodynamics" dictionary
    explicit beadChain(const dictionary& dict);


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
