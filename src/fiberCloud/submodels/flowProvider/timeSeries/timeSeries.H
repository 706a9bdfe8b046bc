/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::flowProviderModels::timeSeries

Description
    A transient flow replayed from the written times of a finished run of
    a separate case (pimpleFoam, interFoam, ...). At fiber time t the flow
    is linear in time between the two written times t_i <= t <= t_i+1
    that bracket it:
        f(t) = (1 - w) f(t_i) + w f(t_i+1),   w = (t - t_i)/(t_i+1 - t_i),
    for u, Omega, eta (and gradU): the samples of both levels are blended,
    which equals sampling the blended fields as every interpolation model
    is linear in the fields. At most two time levels are held: when t
    passes t_i+1 the older level reads the next time. Each level is a
    flowLevel (U, Omega = curl(U)/2, eta: single phase rho nu, or
    interFoam's mixture mu at that time's alpha). Two phases: the matrix
    fraction (matrixFraction, for the cloud's gas-phase count at write
    times) is alpha1 of the later time t_i+1 of the bracket holding the
    fiber case's current time (not blended: at a write time that is a
    written time of the flow case, that time's alpha1), in the flow cell
    holding the fiber cell's centre; fibers in the gas (alpha1 < 0.5)
    move as tracers of it (docs/model.md "Fibers in the gas phase").

    The fiber run's times are the flow case's times: the fiber case's
    start time and (stopAt endTime) endTime must lie within the written
    times, checked at start-up (FatalIOError naming both times and the
    controlDict to change); a time outside them during the run stops it
    too. Each time's U and viscosity are checked (finite) when that time
    is read; the coverage checks are frozen's (maxOutsideShare). The mesh
    must be static (it is read once per level).

Usage
    \verbatim
    flowProvider
    {
        model       timeSeries;
        timeSeriesCoeffs
        {
            case          "../transient";   // relative to this case
            U             U;                // optional
            interpolation cellPoint;        // optional: cellCentreGradient
            maxOutsideShare 0.5;            // optional, see frozen.H
        }
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        case     | flow case directory (absolute or relative to the fiber case) | yes |
        U        | name of the velocity field            | no      | U
        interpolation | cellPoint or cellCentreGradient  | no      | cellPoint
        maxOutsideShare | see frozen.H                    | no      | 0.5
        decomposed | parallel run: read the processorN parts (not built: stops) or the whole case | no | the flow case has processor0
    \endtable

    Parallel runs read the whole flow case on every processor (its cells
    through the fiber case's cellProcAddressing when it is the fiber
    case's undecomposed mesh, flowCaseParts.H). A decomposed flow case
    stops the run at start-up: a level is read when the fibers reach its
    time, on the processors whose fibers sample it, and a part's read
    exchanges processor-boundary values with the neighbours, which needs
    every processor at once (docs/parallel.md "Stage 2'").

SourceFiles
    timeSeries.C

\*---------------------------------------------------------------------------*/

#ifndef flowProviderModels_timeSeries_H
#define flowProviderModels_timeSeries_H

#include "sampledFlowProvider.H"
#include "flowLevel.H"
#include "matrixFractionField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{

/*---------------------------------------------------------------------------*\
                         Class timeSeries Declaration
\*---------------------------------------------------------------------------*/

class timeSeries
:
    public sampledFlowProvider
{
    // Private data

        //- The flow case directory
        fileName caseDir_;

        //- Its written times (at least two)
        instantList times_;

        //- Two time levels, each with its own Time and mesh
        mutable autoPtr<flowLevel> level_[2];

        //- Index in times_ of the time each level holds (-1: none)
        mutable label held_[2];

        //- alpha1 of two written times at points (index(): in times_)
        mutable autoPtr<matrixFractionField> alpha_[2];

        //- The fiber case's time of the last matrixFraction and the
        //  index in times_ of the level that answered it
        mutable scalar alphaTime_;
        mutable label alphaIndex_;



    // Private Member Functions

        //- The level holding times_[i], loading it if needed (never into
        //  the level that holds keep)
        const flowLevel& level(const label i, const label keep) const;

        //- Index i of the bracket [t_i, t_i+1] of written times holding
        //  time t (clamped to the first and the last bracket)
        label bracket(const scalar t) const;

        //- alpha1 of times_[i] at points (never replacing that of keep)
        const matrixFractionField& alphaLevel
        (
            const label i,
            const label keep
        ) const;


public:

    //- Runtime type information
    TypeName("timeSeries");


    //- Construct from the "flowProvider" dictionary
    timeSeries(const dictionary& dict, const fvMesh& mesh, const scalar rho);


    //- Destructor
    virtual ~timeSeries();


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
            return level_[0]->twoPhase();
        }

        scalar matrixViscosity(const scalar gdot, word& model) const override
        {
            return level_[0]->matrixViscosity(gdot, model);
        }

        word matrixFractionName() const override
        {
            return level_[0]->alpha1Name();
        }

        //- alpha1 in the flow cell of celli at the later time t_i+1 of
        //  the bracket holding the fiber case's current time (two
        //  phases; else 1)
        scalar matrixFraction(const label celli) const override;

        //- alpha1 at x at time t: linear in time between the bracket's
        //  written times, each interpolated as the flow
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
