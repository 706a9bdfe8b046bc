/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::bendingModel

Description
    Run-time selection of the hinge bending (MODEL.md "Bending"). The
    moments themselves (E I theta/l_h, and their linearisation for the
    implicit form) are assembled by the core chain solve
    (fiberCore::HingeBending, FiberStepper); a model here only sets the
    switches the stepper reads. E and d come from the cloud's material.
    "none" has active() == false: no hinge moments, each segment then
    turns freely about its hinges.

Usage
    \verbatim
    bending
    {
        model       linearHinge;        // none | linearHinge
        linearHingeCoeffs { implicit true; }
    }
    \endverbatim

    \table
        Property    | Description                   | Required | Default
        model       | none or linearHinge           | yes      |
        \<model\>Coeffs | coefficients of the model | no       |
    \endtable

SourceFiles
    bendingModel.C
    bendingModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef bendingModel_H
#define bendingModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "bending/HingeBending.H"
#include "bending/HingeLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class bendingModel Declaration
\*---------------------------------------------------------------------------*/

class bendingModel
{
protected:

    //- The \<type\>Coeffs sub-dictionary (empty if absent)
    const dictionary coeffs_;


public:

    //- Runtime type information
    TypeName("bendingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        bendingModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Construct from the concern's dictionary and the model name
        bendingModel(const dictionary& dict, const word& type);

        //- Select from the "bending" sub-dictionary of dict
        static autoPtr<bendingModel> New(const dictionary& dict);


    //- Destructor
    virtual ~bendingModel() = default;


    // Member Functions

        //- False only for "none"
        virtual bool active() const
        {
            return true;
        }

        //- Linearise the hinge moments into the chain solve
        virtual bool implicit() const = 0;

        //- The hinge spring the core stepper calls (null: no bending)
        virtual const fiberCore::HingeLaw* law() const = 0;

        //- The settings handed to the core stepper
        fiberCore::HingeBending settings() const
        {
            fiberCore::HingeBending b;
            b.active = active();
            b.implicit = active() && implicit();
            b.law = law();
            return b;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
