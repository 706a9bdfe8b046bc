/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::wallModels::noWall

Description
    No wall interaction (keyword "none"): active() is false.

Usage
    \verbatim
    wall { model none; }
    \endverbatim

SourceFiles
    noWall.C

\*---------------------------------------------------------------------------*/

#ifndef wallModels_noWall_H
#define wallModels_noWall_H

#include "wallModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace wallModels
{

/*---------------------------------------------------------------------------*\
                          Class noWall Declaration
\*---------------------------------------------------------------------------*/

class noWall
:
    public wallModel
{
public:

    //- Runtime type information
    TypeName("none");


    //- Construct from the "wall" dictionary
    noWall(const dictionary& dict, const polyMesh& mesh);

    bool active() const override
    {
        return false;
    }

    label contactLoads
    (
        const std::vector<fiberCore::Segment>&,
        const std::vector<fiberCore::Vector3>&,
        const std::vector<fiberCore::Vector3>&,
        const fiberCore::ContactParameters&,
        fiberCore::SegmentLoads&
    ) override
    {
        return 0;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace wallModels
} // End namespace Foam

#endif

// ************************************************************************* //
