/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::breakageModels::noBreakage

Description
    No breakage (keyword "none"): active() is false.

Usage
    \verbatim
    breakage { model none; }
    \endverbatim

SourceFiles
    noBreakage.C

\*---------------------------------------------------------------------------*/

#ifndef breakageModels_noBreakage_H
#define breakageModels_noBreakage_H

#include "breakageModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace breakageModels
{

/*---------------------------------------------------------------------------*\
                          Class noBreakage Declaration
\*---------------------------------------------------------------------------*/

class noBreakage
:
    public breakageModel
{

public:

    //- Runtime type information
    TypeName("none");


    //- Construct from the "breakage" dictionary
    explicit noBreakage(const dictionary& dict);

    bool active() const override
    {
        return false;
    }

    label breakFibers(fiberCore::FiberSet&, const label) const override
    {
        return 0;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace breakageModels
} // End namespace Foam

#endif

// ************************************************************************* //
