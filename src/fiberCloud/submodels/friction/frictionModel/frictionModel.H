/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::frictionModel

Description
    Run-time selection of the contact friction (MODEL.md "Contacts and
    friction"): explicit, regularised Coulomb friction computed by the core
    with the contact forces (fiber pairs and walls), from the rates of the
    last step. Needs an active contact model. "none" has active() == false
    (mu = 0: the core then gets no rates and skips the tangential part).

Usage
    \verbatim
    friction
    {
        model       coulomb;            // none | coulomb
        coulombCoeffs { mu 0.3; }
    }
    \endverbatim
    A missing "friction" dictionary means "none".

SourceFiles
    frictionModel.C
    frictionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef frictionModel_H
#define frictionModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "contact/FrictionLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class frictionModel Declaration
\*---------------------------------------------------------------------------*/

class frictionModel
:
    public fiberCore::FrictionLaw
{
protected:

    //- The \<type\>Coeffs sub-dictionary (empty if absent)
    const dictionary coeffs_;


public:

    //- Runtime type information
    TypeName("frictionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        frictionModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Construct from the concern's dictionary and the model name
        frictionModel(const dictionary& dict, const word& type);

        //- Select from the "friction" sub-dictionary of dict (absent:
        //  "none")
        static autoPtr<frictionModel> New(const dictionary& dict);


    //- Destructor
    virtual ~frictionModel() = default;


    // Member Functions

        //- False only for "none": the cloud then skips the concern
        virtual bool active() const
        {
            return true;
        }

        //- Take the contact model's reference scales, shear rate [1/s]
        //  and segment length [m] (the contact model calls it when it
        //  starts, before any force())
        virtual void start(const scalar shearRateRef, const scalar lRef) = 0;

        // The law itself, fiberCore::FrictionLaw::force(fN, dvt, f): the
        // pair and wall contacts call it for every contact
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
