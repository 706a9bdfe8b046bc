/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::flowProviderModel

Description
    Run-time selection of the matrix flow the fibers see (MODEL.md
    "Hydrodynamics"). A model is the core's flow interface
    (fiberCore::FlowField): at given points and time it returns u,
    Omega = curl(u)/2 and the dynamic viscosity eta = rho nu, rho the
    matrix density of the cloud's material block. Always names a model.

    Before a fiber's step the cloud hands the model the cell of the
    fiber's first segment (setSeedCell); a mesh-based model starts its
    point location there.

    A two-phase flow (interFoam) answers twoPhase() and the matrix
    phase's volume fraction alpha1 in a cell (matrixFraction): the cloud
    counts the segments in the gas (alpha1 < 0.5) at write times, which
    move as tracers of the gas (docs/model.md "Fibers in the gas phase").
    The default is a single phase: no field, alpha1 = 1, nothing counted.

Usage
    \verbatim
    flowProvider
    {
        model       analytic;   // analytic | frozen | timeSeries | live
        analyticCoeffs { flow simpleShear; shearRate 1; nu 1; }
    }
    \endverbatim

    \table
        Property    | Description                   | Required | Default
        model       | analytic frozen timeSeries live | yes    |
        \<model\>Coeffs | coefficients of the model | yes      |
    \endtable

SourceFiles
    flowProviderModel.C
    flowProviderModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef flowProviderModel_H
#define flowProviderModel_H

#include "fvMesh.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "flow/FlowField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class flowProviderModel Declaration
\*---------------------------------------------------------------------------*/

class flowProviderModel
:
    public fiberCore::FlowField
{
protected:

    //- The \<type\>Coeffs sub-dictionary
    const dictionary coeffs_;

    //- The fiber case's mesh
    const fvMesh& mesh_;

    //- Matrix density [kg/m^3]: eta = rho nu
    const scalar rho_;


    // Protected Member Functions

        //- The \<type\>Coeffs sub-dictionary of dict (stops when absent)
        static const dictionary& coeffsDict
        (
            const dictionary& dict,
            const word& type
        );


public:

    //- Runtime type information
    TypeName("flowProviderModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        flowProviderModel,
        dictionary,
        (const dictionary& dict, const fvMesh& mesh, const scalar rho),
        (dict, mesh, rho)
    );


    // Constructors

        //- Construct from the concern's dictionary and the model name
        flowProviderModel
        (
            const dictionary& dict,
            const word& type,
            const fvMesh& mesh,
            const scalar rho
        );

        //- Select from the "flowProvider" sub-dictionary of dict
        static autoPtr<flowProviderModel> New
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const scalar rho
        );


    //- Destructor
    virtual ~flowProviderModel() = default;


    // Member Functions

        //- Cell of the fiber case's mesh where the next sample() starts
        //  its point location (-1: none); only mesh-based models use it
        virtual void setSeedCell(const label celli) const
        {}

        //- The fiber whose points the next sample() calls hold: its
        //  segments' cells (fiber case mesh), hinges x[0..N], directions
        //  p and lengths l (valid until the next call). Mesh-based models
        //  seed their search with it (cellPoint) or sample per segment
        //  (cellCentreGradient); the default seeds with cells[0]
        virtual void setFiber
        (
            const labelUList& cells,
            const fiberCore::Vector3* x,
            const fiberCore::Vector3* p,
            const double* l
        ) const
        {
            setSeedCell(cells.size() ? cells[0] : -1);
        }

        //- Sample points that lay outside the flow domain so far
        virtual label nOutside() const
        {
            return 0;
        }

        //- The flow has two phases (interFoam's transportProperties with
        //  an entry "phases"): matrixFraction is the first phase's volume
        //  fraction; false (the default): a single phase, matrixFraction
        //  is 1 and need not be asked
        virtual bool twoPhase() const
        {
            return false;
        }

        //- The matrix's dynamic viscosity [Pa s] at a uniform shear rate
        //  gdot (two phases: the first, polymer phase's), for the contact
        //  law's default eta (matrixViscosity.H); -1 (the default): the
        //  provider cannot tell, the cloud takes the flow's mean on the
        //  fibers. model: what it evaluated
        virtual scalar matrixViscosity(const scalar gdot, word& model) const
        {
            return -1;
        }

        //- Name of the matrix phase's volume fraction field (two phases,
        //  e.g. alpha.water; single phase: empty)
        virtual word matrixFractionName() const
        {
            return word::null;
        }

        //- Volume fraction alpha1 of the matrix phase (the first of
        //  "phases (...)") in cell celli of the fiber case's mesh, at the
        //  flow's current time (see the model); single phase: 1. Meant
        //  for occasional checks (write times), not for every sample
        virtual scalar matrixFraction(const label celli) const
        {
            return 1;
        }

        //- alpha1 of the matrix phase at point x at fiber time t,
        //  interpolated as the flow is (the provider's interpolation model:
        //  cellPoint, or the cell value and gradient of
        //  cellCentreGradient; linear in time between the provider's time
        //  levels), and its cell gradient gradAlpha (the same blend);
        //  celli: the cell of the fiber case's mesh the point location
        //  starts from (-1: none). For the free-surface rule (docs/model.md
        //  "Fibers at a free surface"). Single phase (the default), or a
        //  point outside the flow mesh: 1 and a zero gradient
        virtual scalar matrixFractionAt
        (
            const point& x,
            const label celli,
            const scalar t,
            vector& gradAlpha
        ) const
        {
            gradAlpha = Zero;
            return 1;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
