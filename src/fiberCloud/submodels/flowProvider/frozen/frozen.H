/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::flowProviderModels::frozen

Description
    A steady flow read once from a time of a separate flow case (e.g. a
    converged simpleFoam or a stopped interFoam run): its mesh, U,
    Omega = fvc::curl(U)/2 and the viscosity of its
    constant/transportProperties (see flowLevel: single phase eta = rho nu
    with nu evaluated at the read U; two phases (interFoam) eta = mu of
    incompressibleTwoPhaseMixture at the read alpha). Two phases: the
    matrix fraction (matrixFraction, for the cloud's gas-phase count at
    write times) is alpha1 of the read time in the flow cell holding the
    fiber cell's centre; fibers in the gas (alpha1 < 0.5) move as tracers
    of it (docs/model.md "Fibers in the gas phase").

    The samples are taken by the selected interpolation model (cellPoint:
    each point located by a face walk and interpolated; or
    cellCentreGradient: the linear field of the segment centre's cell,
    see interpolationModel.H and flowSampler.H for the point location,
    the periodic images and the points outside the domain).

Usage
    \verbatim
    flowProvider
    {
        model       frozen;
        frozenCoeffs
        {
            case          "../couette";   // relative to this case
            time          latestTime;     // or a time value, e.g. 500
            U             U;              // optional, field name
            interpolation cellPoint;      // optional: cellCentreGradient
            maxOutsideShare 0.5;          // optional, see below
            decomposed    true;           // optional, parallel runs only
        }
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        case     | flow case directory (absolute or relative to the fiber case) | yes |
        time     | latestTime or a time of the flow case | yes     |
        U        | name of the velocity field            | no      | U
        interpolation | cellPoint or cellCentreGradient  | no      | cellPoint
        maxOutsideShare | largest share of segments / samples in the fiber mesh outside the flow mesh, (0, 1] | no | 0.5
        decomposed | parallel run: each processor reads its processorN part of the flow case (else the whole case) | no | the flow case has processor0
    \endtable

    Parallel runs (docs/parallel.md "Stage 2'", flowCaseParts.H): a flow
    case decomposed like the fiber case is read by parts, each processor
    its own, checked at start-up (the same number of processors, the same
    counts and cells per processor; latestTime of the parts not older
    than a time of the undecomposed case); the samples use the segments'
    own cells. Fibers across processors need the whole flow case
    (decomposed false): with parts they stop the run. An undecomposed flow
    case is read whole by every processor, its cells found through the
    fiber case's cellProcAddressing when it is the fiber case's mesh.

    Checked at start-up: the case directory and its system/controlDict,
    the time, the field U (a missing file lists the files of that time),
    U and the viscosity finite (flowLevel), and, on a mesh other than the
    fiber case's, that the flow mesh covers the fibers (the bounding boxes
    overlap, at most maxOutsideShare of the segment centres outside it);
    during the run, at most maxOutsideShare of a step's samples in the
    fiber case's mesh outside the flow mesh (see flowSampler.H). Each
    failure stops the run with a message naming the keyword.

SourceFiles
    frozen.C

\*---------------------------------------------------------------------------*/

#ifndef flowProviderModels_frozen_H
#define flowProviderModels_frozen_H

#include "sampledFlowProvider.H"
#include "flowLevel.H"
#include "matrixFractionField.H"
#include "flowCaseParts.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{

//- The flow case directory of a provider's "case" entry (relative to the
//  fiber case), checked for system/controlDict
fileName flowCaseDir(const dictionary& coeffs, const fvMesh& fiberMesh);


/*---------------------------------------------------------------------------*\
                           Class frozen Declaration
\*---------------------------------------------------------------------------*/

class frozen
:
    public sampledFlowProvider
{
    // Private data

        //- The flow case directory
        fileName caseDir_;

        //- The flow at the chosen time
        autoPtr<flowLevel> level_;

        //- alpha1 of that time at points (made on first use)
        mutable autoPtr<matrixFractionField> alpha_;



    // Private Member Functions

        //- The flow case's time of the "time" entry
        instant flowTime(const instantList& times) const;

        //- A decomposed flow case read at latestTime t: stop when its
        //  undecomposed case has a later time
        void checkPartTime(const instant& t) const;

        //- alpha1 at points (two phases; made on first use)
        const matrixFractionField& alpha() const;


public:

    //- Runtime type information
    TypeName("frozen");


    //- Construct from the "flowProvider" dictionary
    frozen(const dictionary& dict, const fvMesh& mesh, const scalar rho);


    //- Destructor
    virtual ~frozen();


    // Member Functions

        void sample
        (
            const fiberCore::Vector3* x,
            int n,
            double t,
            fiberCore::FlowSample* out
        ) const override;

        //- Two phases: the flow case's transportProperties names them
        bool twoPhase() const override
        {
            return level_->twoPhase();
        }

        scalar matrixViscosity(const scalar gdot, word& model) const override
        {
            return level_->matrixViscosity(gdot, model);
        }

        word matrixFractionName() const override
        {
            return level_->alpha1Name();
        }

        //- alpha1 of the read time in the flow cell of celli (two phases;
        //  else 1)
        scalar matrixFraction(const label celli) const override;

        //- alpha1 of the read time at x (interpolated as the flow)
        scalar matrixFractionAt
        (
            const point& x,
            const label celli,
            const scalar t,
            vector& gradAlpha
        ) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace flowProviderModels
} // End namespace Foam

#endif

// ************************************************************************* //
