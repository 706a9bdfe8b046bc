/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::frictionModels::noFriction

Description
    No friction (keyword "none"): mu = 0, active() is false.

Usage
    \verbatim
    friction { model none; }
    \endverbatim

SourceFiles
    noFriction.C

\*---------------------------------------------------------------------------*/

#ifndef frictionModels_noFriction_H
#define frictionModels_noFriction_H

#include "frictionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionModels
{

/*---------------------------------------------------------------------------*\
                          Class noFriction Declaration
\*---------------------------------------------------------------------------*/

class noFriction
:
    public frictionModel
{

public:

    //- Runtime type information
    TypeName("none");


    //- Construct from the "friction" dictionary
    explicit noFriction(const dictionary& dict);

    bool active() const override
    {
        return false;
    }

    void start(const scalar, const scalar) override
    {}

    bool force
    (
        double,
        const fiberCore::Vector3&,
        fiberCore::Vector3&
    ) const override
    {
        return false;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionModels
} // End namespace Foam

#endif

// ************************************************************************* //
