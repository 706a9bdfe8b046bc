/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::integratorModel

Description
    Run-time selection of the time integration of the fiber rates
    (docs/model.md "Time integration"): a model provides the core's
    fiberCore::TimeIntegrator that the stepper calls for every fiber and
    step. The chain solver and its residual tolerance are read here from
    <model>Coeffs for every scheme (the form of earlier releases, the two
    keywords directly in "integrator", is still read, with a note). The
    time step is the case's deltaT.

Usage
    \verbatim
    integrator
    {
        model       adamsBashforth2;    // euler | adamsBashforth2 | bdf2
        adamsBashforth2Coeffs           // optional
        {
            solver      block;          // block | banded
            residualTol 1e-10;
        }
    }
    \endverbatim

    \table
        Property    | Description                        | Required | Default
        model       | euler, adamsBashforth2 or bdf2     | yes      |
        solver      | chain solver: block or banded      | no       | block
        residualTol | max non-dimensional constraint residual | no  | 1e-10
    \endtable

SourceFiles
    integratorModel.C
    integratorModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef integratorModel_H
#define integratorModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "integrate/TimeIntegrator.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class integratorModel Declaration
\*---------------------------------------------------------------------------*/

class integratorModel
{
protected:

    //- The \<type\>Coeffs sub-dictionary (empty if absent)
    const dictionary coeffs_;

    //- Chain solver
    fiberCore::ChainSolver solver_;

    //- Tolerance on the non-dimensional constraint residual
    scalar residualTol_;


public:

    //- Runtime type information
    TypeName("integratorModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        integratorModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Construct from the concern's dictionary and the model name
        integratorModel(const dictionary& dict, const word& type);

        //- Select from the "integrator" sub-dictionary of dict
        static autoPtr<integratorModel> New(const dictionary& dict);


    //- Destructor
    virtual ~integratorModel() = default;


    // Member Functions

        //- The core's time integrator
        virtual const fiberCore::TimeIntegrator& core() const = 0;

        //- Stepper settings with the given bending switches
        fiberCore::StepperSettings settings
        (
            const fiberCore::HingeBending& bending
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
