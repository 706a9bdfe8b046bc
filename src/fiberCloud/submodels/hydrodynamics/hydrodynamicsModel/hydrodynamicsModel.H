/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::hydrodynamicsModel

Description
    Run-time selection of the hydrodynamic resistance of the segments
    (MODEL.md "Hydrodynamics"): each model owns one core model
    (fiberCore::HydrodynamicModel) that the fiber stepper uses.
    Always names a model (there is no "none").

Usage
    In constant/fiberCloudProperties:
    \verbatim
    hydrodynamics
    {
        model       slenderBody;        // beadChain | slenderBody | passiveTracer
        slenderBodyCoeffs { nGauss 2; } // optional
    }
    \endverbatim

    \table
        Property    | Description                   | Required | Default
        model       | beadChain, slenderBody or passiveTracer | yes |
        \<model\>Coeffs | coefficients of the model | no       |
    \endtable

SourceFiles
    hydrodynamicsModel.C
    hydrodynamicsModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef hydrodynamicsModel_H
#define hydrodynamicsModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "hydrodynamics/HydrodynamicModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class hydrodynamicsModel Declaration
\*---------------------------------------------------------------------------*/

class hydrodynamicsModel
{
protected:

    //- The \<type\>Coeffs sub-dictionary (empty if absent)
    const dictionary coeffs_;


public:

    //- Runtime type information
    TypeName("hydrodynamicsModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        hydrodynamicsModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Construct from the concern's dictionary and the model name
        hydrodynamicsModel(const dictionary& dict, const word& type);

        //- Select from the "hydrodynamics" sub-dictionary of dict
        static autoPtr<hydrodynamicsModel> New(const dictionary& dict);


    //- Destructor
    virtual ~hydrodynamicsModel() = default;


    // Member Functions

        //- The core model the stepper uses
        virtual const fiberCore::HydrodynamicModel& core() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
