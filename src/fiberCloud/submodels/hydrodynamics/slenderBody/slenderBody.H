/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::hydrodynamicsModels::slenderBody

Description
    Local anisotropic slender-body resistance with a rotational term
    calibrated to Jeffery-Cox (MODEL.md "slenderBody",
    fiberCore::SlenderBody): a rigid straight fiber of aspect ratio rp
    follows Jeffery with re = 1.24 rp/sqrt(ln rp), T gdot = 2 pi (re + 1/re).

Usage
    \verbatim
    hydrodynamics
    {
        model       slenderBody;
        slenderBodyCoeffs
        {
            nGauss      2;
        }
    }
    \endverbatim

    \table
        Property | Description                   | Required | Default
        model    | slenderBody                   | yes      |
        nGauss   | Gauss points per segment 1..4 | no       | 2
    \endtable

SourceFiles
    slenderBody.C

\*---------------------------------------------------------------------------*/

#ifndef hydrodynamicsModels_slenderBody_H
#define hydrodynamicsModels_slenderBody_H

#include "hydrodynamicsModel.H"
#include "hydrodynamics/SlenderBody.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace hydrodynamicsModels
{

/*---------------------------------------------------------------------------*\
                         Class slenderBody Declaration
\*---------------------------------------------------------------------------*/

class slenderBody
:
    public hydrodynamicsModel
{
    //- The core model
    fiberCore::SlenderBody model_;


public:

    //- Runtime type information
    TypeName("slenderBody");


    //- Construct from the "hydrodynamics" dictionary
    explicit slenderBody(const dictionary& dict);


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
