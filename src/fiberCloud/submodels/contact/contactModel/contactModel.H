/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::contactModel

Description
    Run-time selection of the fiber-fiber contact law (docs/model.md
    "Contacts"). The cloud's contact manager (fiberContactManager) keeps a
    fiberCore::VerletList of all segments and asks the model for the loads
    of the listed pairs (addLoads) into the SegmentLoads the stepper adds
    to each segment's balance; the model owns its contact parameters
    (start), the Verlet skin and the same-fiber exclusion. Friction is the
    friction model's law, which start() hands to the parameters; the wall
    model uses the same parameters: friction and walls need an active
    contact model. "none" has active() == false: no contact search.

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
#include "neighbour/NeighbourPair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class frictionModel;

/*---------------------------------------------------------------------------*\
                        Class contactModel Declaration
\*---------------------------------------------------------------------------*/

class contactModel
{
protected:

    //- The \<type\>Coeffs sub-dictionary (empty if absent)
    const dictionary coeffs_;

    //- The contact law of the run (start)
    fiberCore::ContactParameters par_;

    //- The pair with the largest normal force in the last addLoads (a law
    //  that does not track it leaves fN 0: no overlap check)
    mutable fiberCore::LargestContact largest_;

    //- The pairs of the last addLoads inside the cut-off (indices into
    //  its pair list; a law that does not list them leaves it empty)
    mutable std::vector<int> activePairs_;

    //- Reference fiber length [m] for the force scale (0: unknown, the
    //  law falls back on the segment length)
    scalar LRef_ = 0;

    //- The dynamic viscosity the law was started with [Pa s]
    scalar etaUsed_ = 0;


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

        //- Set the contact law for segments of reference length lRef [m]
        //  in a matrix of reference dynamic viscosity etaRef [Pa s] (the
        //  flow's, unless the law is given its own; the core's
        //  ContactParameters::defaults where not given), with the friction
        //  law of the run (started here)
        virtual void start
        (
            const scalar lRef,
            const scalar etaRef,
            frictionModel& friction
        ) = 0;

        //- The dynamic viscosity [Pa s] the law was given in its own
        //  coefficients (0: none, it takes the flow's)
        virtual scalar etaGiven() const
        {
            return 0;
        }

        //- The contact law (after start)
        const fiberCore::ContactParameters& parameters() const
        {
            return par_;
        }

        //- The pair with the largest normal force in the last addLoads
        //  (segment indices of the FiberSet; fN 0: none tracked)
        const fiberCore::LargestContact& largest() const
        {
            return largest_;
        }

        //- Set largest() (the contact manager: its indices into the
        //  FiberSet, from those of the neighbour search's segment order)
        void setLargest(const fiberCore::LargestContact& c) const
        {
            largest_ = c;
        }

        //- The 2-D planar mode (after start): contact normals in the plane
        //  (docs/model.md "2-D planar mode")
        void setPlanar(const fiberCore::PlanarMode& planar)
        {
            par_.planar = planar;
        }

        //- The step the implicit response is built for [s]
        void setStep(const scalar dt)
        {
            par_.dt = dt;
        }

        //- The reference fiber length [m] (before start)
        void setFiberLength(const scalar L)
        {
            LRef_ = L;
        }

        //- The dynamic viscosity of the law's force scale [Pa s] (start)
        scalar etaUsed() const
        {
            return etaUsed_;
        }

        //- The pairs inside the cut-off in the last addLoads
        const std::vector<int>& activePairs() const
        {
            return activePairs_;
        }

        //- Add the contact loads of the listed pairs of segments (v, w:
        //  the rates of the last solve, empty: at rest) to loads; returns
        //  the number of active contacts
        virtual label addLoads
        (
            const std::vector<fiberCore::Segment>& segments,
            const std::vector<fiberCore::Vector3>& v,
            const std::vector<fiberCore::Vector3>& w,
            const std::vector<fiberCore::NeighbourPair>& pairs,
            fiberCore::SegmentLoads& loads
        ) const = 0;

        //- Reference shear rate of the case [1/s] (never the local one)
        virtual scalar shearRateRef() const = 0;

        //- Verlet-list skin [m] for the largest segment radius a
        virtual scalar skin(const scalar a) const = 0;

        //- Same-fiber index distance that is skipped (0: automatic)
        virtual label nExcluded() const = 0;

        //- The skin follows the cost rule at each build
        //  (docs/core-contact.md section 10) instead of skin(a)
        virtual bool skinAuto() const
        {
            return false;
        }

        //- The rule's cost ratio beta (a build over one list pass)
        virtual scalar skinCostRatio() const
        {
            return 11;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
