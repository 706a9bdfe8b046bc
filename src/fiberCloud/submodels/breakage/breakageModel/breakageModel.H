/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::breakageModel

Description
    Run-time selection of hinge breakage (MODEL.md "Breakage"). The check
    and the split are the core's (fiberCore::HingeBreakage,
    FiberSet::splitFiber) with the material's sigmaU and E and the
    segments' d; the cloud renumbers the pieces (new unique fiber ids from
    a counter kept across restarts) and keeps the two new ends of a split
    out of each other's contact list until they separate (the "family",
    see fiberCloud). "none" has active() == false.

Usage
    \verbatim
    breakage
    {
        model       criticalAngle;      // none | criticalAngle
        criticalAngleCoeffs { breakagePeriod 10; }
    }
    \endverbatim
    A missing "breakage" dictionary means "none".

SourceFiles
    breakageModel.C
    breakageModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef breakageModel_H
#define breakageModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "state/FiberSet.H"
#include "breakage/HingeBreakage.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class breakageModel Declaration
\*---------------------------------------------------------------------------*/

class breakageModel
{
protected:

    //- The \<type\>Coeffs sub-dictionary (empty if absent)
    const dictionary coeffs_;


public:

    //- Runtime type information
    TypeName("breakageModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        breakageModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Construct from the concern's dictionary and the model name
        breakageModel(const dictionary& dict, const word& type);

        //- Select from the "breakage" sub-dictionary of dict (absent:
        //  "none")
        static autoPtr<breakageModel> New(const dictionary& dict);


    //- Destructor
    virtual ~breakageModel() = default;


    // Member Functions

        //- False only for "none": the cloud then skips the concern
        virtual bool active() const
        {
            return true;
        }

        //- Cut the fibers that fail on this step (counted from the start
        //  of the simulation: a restart keeps the phase). The pieces of a
        //  cut fiber take new ids from fibers.nextId (FiberSet::splitFiber).
        //  Returns the number of cuts
        virtual label breakFibers
        (
            fiberCore::FiberSet& fibers,
            const label step
        ) const = 0;

        //- breakFibers, and one record per cut appended to cuts (the
        //  breakage event log): the cut fiber's id, the ids of the pieces
        //  on either side, the hinge index, theta, theta_crit and the
        //  hinge position. This default finds the cuts from the pieces
        //  (fiberCore::findCuts: any law that cuts with
        //  FiberSet::splitFiber) and reports theta_crit as NaN; a law that
        //  knows its critical angle overrides it
        virtual label breakAndRecord
        (
            fiberCore::FiberSet& fibers,
            const label step,
            std::vector<fiberCore::HingeCut>& cuts
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
