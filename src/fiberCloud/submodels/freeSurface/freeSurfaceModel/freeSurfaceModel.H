/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::freeSurfaceModel

Description
    Run-time selection of the rule that keeps the fibers in the matrix
    phase of a two-phase flow (interFoam), docs/model.md "Fibers at a free
    surface": the alpha1 = 0.5 iso-surface is a free surface that the
    fibers do not cross, so that no segment centre sits where alpha1,
    interpolated at the fiber's time with the flow provider's
    interpolation, is below 0.5.

    - none (the default, also when the sub-dictionary is absent): no
      rule, nothing computed (fibers in the gas move as tracers of it,
      "Fibers in the gas phase");
    - alphaProjection: after each fiber's step, a fiber with a segment
      centre at alpha1 < 0.5 is translated rigidly along grad(alpha1)
      back into the matrix (see alphaProjection.H).

    An active rule needs a two-phase flow (FatalIOError otherwise). The
    cloud checks the rule at every write time, before anything is
    written: a segment centre at alpha1 < 0.5 - 1e-9 stops the run.

Usage
    \verbatim
    freeSurface
    {
        model       alphaProjection;    // none | alphaProjection
        alphaProjectionCoeffs { alphaTarget 0.501; maxIterations 20; }
    }
    \endverbatim

SourceFiles
    freeSurfaceModel.C
    freeSurfaceModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef freeSurfaceModel_H
#define freeSurfaceModel_H

#include "dictionary.H"
#include "vector.H"
#include "labelList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "state/FiberSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class flowProviderModel;

/*---------------------------------------------------------------------------*\
                       Class freeSurfaceModel Declaration
\*---------------------------------------------------------------------------*/

class freeSurfaceModel
{
protected:

    //- The \<type\>Coeffs sub-dictionary (empty when absent)
    const dictionary coeffs_;


public:

    //- The free surface: the iso-surface alpha1 = alphaFree
    static constexpr scalar alphaFree = 0.5;

    //- Runtime type information
    TypeName("freeSurfaceModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        freeSurfaceModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Construct from the concern's dictionary and the model name
        freeSurfaceModel(const dictionary& dict, const word& type);

        //- Select from the optional "freeSurface" sub-dictionary of dict
        //  (absent: none)
        static autoPtr<freeSurfaceModel> New(const dictionary& dict);


    //- Destructor
    virtual ~freeSurfaceModel() = default;


    // Member Functions

        //- The rule acts (false: none, nothing is computed)
        virtual bool active() const = 0;

        //- Check at start-up that the flow suits the rule (an active rule
        //  needs two phases: FatalIOError naming dict, the properties)
        void start(const dictionary& dict, const flowProviderModel& flow)
            const;

        //- After the step of fiber f of fibers to time t: keep its segment
        //  centres at alpha1 >= 0.5 (cells: its segments' cells at the
        //  start of the step, the hints of the point location). Returns
        //  the length of the displacement applied [m] (0: none); stops
        //  the run when the rule cannot be met
        virtual scalar constrain
        (
            fiberCore::FiberSet& fibers,
            const int f,
            const labelUList& cells,
            const flowProviderModel& flow,
            const scalar t
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
