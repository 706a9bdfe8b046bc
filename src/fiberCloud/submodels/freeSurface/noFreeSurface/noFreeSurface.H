/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::freeSurfaceModels::noFreeSurface

Description
    No free-surface rule (keyword "none", the default): active() is false
    and nothing is computed; fibers carried into the gas move as tracers
    of it (docs/model.md "Fibers in the gas phase").

Usage
    \verbatim
    freeSurface { model none; }
    \endverbatim

SourceFiles
    noFreeSurface.C

\*---------------------------------------------------------------------------*/

#ifndef freeSurfaceModels_noFreeSurface_H
#define freeSurfaceModels_noFreeSurface_H

#include "freeSurfaceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace freeSurfaceModels
{

/*---------------------------------------------------------------------------*\
                        Class noFreeSurface Declaration
\*---------------------------------------------------------------------------*/

class noFreeSurface
:
    public freeSurfaceModel
{

public:

    //- Runtime type information
    TypeName("none");


    //- Construct from the "freeSurface" dictionary
    explicit noFreeSurface(const dictionary& dict);

    bool active() const override
    {
        return false;
    }

    scalar constrain
    (
        fiberCore::FiberSet&,
        const int,
        const labelUList&,
        const flowProviderModel&,
        const scalar
    ) const override
    {
        return 0;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace freeSurfaceModels
} // End namespace Foam

#endif

// ************************************************************************* //
