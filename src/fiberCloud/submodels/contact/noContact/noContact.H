/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::contactModels::noContact

Description
    No fiber-fiber contact (keyword "none"): active() is false, the cloud
    builds no neighbour list and adds no contact loads.

Usage
    \verbatim
    contact { model none; }
    \endverbatim

SourceFiles
    noContact.C

\*---------------------------------------------------------------------------*/

#ifndef contactModels_noContact_H
#define contactModels_noContact_H

#include "contactModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{

/*---------------------------------------------------------------------------*\
                          Class noContact Declaration
\*---------------------------------------------------------------------------*/

class noContact
:
    public contactModel
{

public:

    //- Runtime type information
    TypeName("none");


    //- Construct from the "contact" dictionary
    explicit noContact(const dictionary& dict, const scalar rho);

    bool active() const override
    {
        return false;
    }

    void start(const scalar, const scalar, frictionModel&) override
    {}

    label addLoads
    (
        const std::vector<fiberCore::Segment>&,
        const std::vector<fiberCore::Vector3>&,
        const std::vector<fiberCore::Vector3>&,
        const std::vector<fiberCore::NeighbourPair>&,
        fiberCore::SegmentLoads&
    ) const override
    {
        return 0;
    }

    scalar shearRateRef() const override
    {
        return 0;
    }

    scalar skin(const scalar) const override
    {
        return 0;
    }

    label nExcluded() const override
    {
        return 1;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactModels
} // End namespace Foam

#endif

// ************************************************************************* //
