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
    //- No planes
    const std::vector<fiberCore::WallPlane> planes_;


public:

    //- Runtime type information
    TypeName("none");


    //- Construct from the "wall" dictionary
    noWall(const dictionary& dict, const polyMesh& mesh);

    bool active() const override
    {
        return false;
    }

    const std::vector<fiberCore::WallPlane>& planes() const override
    {
        return planes_;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace wallModels
} // End namespace Foam

#endif

// ************************************************************************* //
