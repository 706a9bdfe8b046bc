/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::contactModel

Description
    Run-time selection of the fiber-fiber contact law (MODEL.md "Contacts").
    The forces are computed by the core (fiberCore::addContactLoads over a
    fiberCore::VerletList of all segments) into the SegmentLoads the
    stepper adds to each segment's balance; a model here gives the
    excluded-volume law, the Verlet skin and the same-fiber exclusion.
    The wall and friction models act through the contact law: both need an
    active contact model. "none" has active() == false: no contact search.

Usage
    \verbatim
    contact
    {
        model       excludedVolume;     // none | excludedVolume
        excludedVolumeCoeffs { nu 1; shearRateRef 1; }
    }
    \endverbatim
    A missing "contact" dictionary means "none".

SourceFiles
    contactModel.C
    contactModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef contactModel_H
#define contactModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "contact/PairContact.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class contactModel Declaration
\*---------------------------------------------------------------------------*/

class contactModel
{
protected:

    //- The \<type\>Coeffs sub-dictionary (empty if absent)
    const dictionary coeffs_;


public:

    //- Runtime type information
    TypeName("contactModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        contactModel,
        dictionary,
        (const dictionary& dict, const scalar rho),
        (dict, rho)
    );


    // Constructors

        //- Construct from the concern's dictionary and the model name
        contactModel(const dictionary& dict, const word& type);

        //- Select from the "contact" sub-dictionary of dict (absent:
        //  "none")
        static autoPtr<contactModel> New(const dictionary& dict, const scalar rho);


    //- Destructor
    virtual ~contactModel() = default;


    // Member Functions

        //- False only for "none": the cloud then skips the concern
        virtual bool active() const
        {
            return true;
        }

        //- The contact law for segments of reference length lRef [m]
        //  (the core's ContactParameters::defaults where not given)
        virtual fiberCore::ContactParameters parameters
        (
            const scalar lRef
        ) const = 0;

        //- Reference shear rate of the case [1/s] (never the local one)
        virtual scalar shearRateRef() const = 0;

        //- Verlet-list skin [m] for the largest segment radius a
        virtual scalar skin(const scalar a) const = 0;

        //- Same-fiber index distance that is skipped (0: automatic)
        virtual label nExcluded() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
