/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "timeSeries.H"
#include "frozen.H"
#include "flowCaseParts.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{
    defineTypeNameAndDebug(timeSeries, 0);
    addToRunTimeSelectionTable(flowProviderModel, timeSeries, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::flowLevel& Foam::flowProviderModels::timeSeries::level
(
    const label i,
    const label keep
) const
{
    for (label k = 0; k < 2; ++k)
    {
        if (held_[k] == i)
        {
            return level_[k]();
        }
    }
    const label k = (keep >= 0 && held_[0] == keep) ? 1 : 0;
    level_[k]->load(times_[i]);
    held_[k] = i;
    return level_[k]();
}


Foam::label Foam::flowProviderModels::timeSeries::bracket
(
    const scalar t
) const
{
    // Written times carry timePrecision digits: a relative tolerance
    const scalar tol =
        1e-9*max(mag(times_.last().value() - times_.first().value()), 1);
    label i = 0;
    while (i + 2 < times_.size() && t > times_[i + 1].value() + tol)
    {
        ++i;
    }
    return i;
}


const Foam::matrixFractionField&
Foam::flowProviderModels::timeSeries::alphaLevel
(
    const label i,
    const label keep
) const
{
    for (label k = 0; k < 2; ++k)
    {
        if (!alpha_[k].valid())
        {
            alpha_[k].reset
            (
                new matrixFractionField
                (
                    level_[0]->mesh(), level_[0]->interp().perPoint()
                )
            );
        }
    }
    for (label k = 0; k < 2; ++k)
    {
        if (alpha_[k]->index() == i)
        {
            return alpha_[k]();
        }
    }
    const label k = (keep >= 0 && alpha_[0]->index() == keep) ? 1 : 0;
    // The flow level of times_[i] (loaded if needed, keeping that of keep)
    alpha_[k]->update(level(i, keep).alpha1(), i);
    return alpha_[k]();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowProviderModels::timeSeries::timeSeries
(
    const dictionary& dict,
    const fvMesh& mesh,
    const scalar rho
)
:
    sampledFlowProvider(dict, typeName, mesh, rho),
    caseDir_(flowCaseDir(coeffs_, mesh)),
    held_{-1, -1},
    alphaTime_(-GREAT),
    alphaIndex_(-1)
{
    const word UName(coeffs_.getOrDefault<word>("U", "U"));
    if (flowCaseParts::decomposed(coeffs_, caseDir_))
    {
        // A level is read when the fibers reach its time, on the
        // processors whose fibers sample it; a decomposed part's read
        // exchanges processor-boundary values (the mesh, the gradient,
        // the point interpolation), which needs every processor at once
        FatalIOErrorInFunction(coeffs_)
            << "Parallel run: the timeSeries flow case " << caseDir_
            << " (keyword case) is decomposed (processor directories, or"
            << " keyword decomposed true): reading a decomposed time series"
            << " is not built (docs/parallel.md \"Stage 2'\"; frozen reads"
            << " its decomposed parts)." << nl
            << "Reconstruct the flow case (reconstructPar -case " << caseDir_
            << ") and set decomposed false in flowProvider/"
            << coeffs_.dictName() << " of constant/fiberCloudProperties"
            << " (or remove its processor directories): every processor then"
            << " reads it whole" << exit(FatalIOError);
    }
    for (label k = 0; k < 2; ++k)
    {
        level_[k].reset(new flowLevel(caseDir_, UName, rho_, coeffs_));
    }
    times_ = level_[0]->times();
    if (times_.size() < 2)
    {
        FatalIOErrorInFunction(coeffs_)
            << "The flow case " << caseDir_ << " (keyword case) has "
            << times_.size() << " written times: timeSeries needs at least"
            << " two (frozen reads one)" << exit(FatalIOError);
    }
    Info<< "        case " << caseDir_ << ", field " << UName << ", "
        << times_.size() << " times " << times_.first().name() << " .. "
        << times_.last().name() << endl;

    // The fiber run must lie within the written times: found at start-up,
    // not when the run gets there (and stops without its final write)
    const Time& rt = mesh.time();
    const scalar tol =
        1e-9*max(mag(times_.last().value() - times_.first().value()), 1);
    const fileName controlDict(rt.controlDict().name());
    if (rt.value() < times_.first().value() - tol)
    {
        FatalIOErrorInFunction(coeffs_)
            << "The fiber case starts at time " << rt.timeName()
            << ", before the first written time " << times_.first().name()
            << " of the flow case " << caseDir_ << " (timeSeries, keyword"
            << " case): outside the written times " << times_.first().name()
            << " .. " << times_.last().name() << "." << nl
            << "Set startTime in " << controlDict << " to a time within"
            << " them" << exit(FatalIOError);
    }
    if
    (
        rt.stopAt() == Time::saEndTime
     && rt.endTime().value() > times_.last().value() + tol
    )
    {
        FatalIOErrorInFunction(coeffs_)
            << "The fiber case's endTime " << rt.endTime().value()
            << " lies outside the written times " << times_.first().name()
            << " .. " << times_.last().name() << " of the flow case "
            << caseDir_ << " (timeSeries, keyword case): after the last"
            << " one, " << times_.last().name() << ", the run would stop,"
            << " without its final write." << nl
            << "Set endTime in " << controlDict << " to at most "
            << times_.last().name() << ", or run the flow case on to "
            << rt.endTime().value() << exit(FatalIOError);
    }

    // The mesh of the first level locates the points
    level(0, -1);
    makeSampler(level_[0]->mesh(), caseDir_);
    const string path(samplePath(word::null));
    Info<< "        flow mesh " << level_[0]->mesh().nCells() << " cells, "
        << path.c_str()
        << (level_[0]->twoPhase() ? "; two-phase mixture mu" : "") << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::flowProviderModels::timeSeries::~timeSeries()
{
    sampler_.clear();
    level_[1].clear();
    level_[0].clear();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::flowProviderModels::timeSeries::sample
(
    const fiberCore::Vector3* x,
    int n,
    double t,
    fiberCore::FlowSample* out
) const
{
    // Written times carry timePrecision digits: a relative tolerance
    const scalar tol =
        1e-9*max(mag(times_.last().value() - times_.first().value()), 1);
    if
    (
        t < times_.first().value() - tol
     || t > times_.last().value() + tol
    )
    {
        FatalErrorInFunction
            << "Fiber time " << t << " is outside the written times "
            << times_.first().name() << " .. " << times_.last().name()
            << " of the flow case " << caseDir_ << " (timeSeries): set the"
            << " fiber case's startTime and endTime within them"
            << exit(FatalError);
    }

    // The bracket [t_i, t_i+1] holding t
    const label i = bracket(t);
    const flowLevel& lo = level(i, i + 1);
    const flowLevel& hi = level(i + 1, i);
    const scalar w = min
    (
        max((t - lo.value())/(hi.value() - lo.value()), 0),
        1
    );
    sampler_->sample(lo.interp(), &hi.interp(), w, x, n, out);
}


Foam::scalar Foam::flowProviderModels::timeSeries::matrixFraction
(
    const label celli
) const
{
    if (!twoPhase())
    {
        return 1;
    }
    const scalar t = mesh_.time().value();
    if (t != alphaTime_)
    {
        alphaIndex_ = bracket(t) + 1;
        alphaTime_ = t;
    }
    // Held after the step's samples, or loaded here when the current
    // time lies past the last samples' bracket (the next step needs it)
    const flowLevel& hi = level(alphaIndex_, alphaIndex_ - 1);
    return hi.alpha1()[sampler_->flowCell(celli)];
}


Foam::scalar Foam::flowProviderModels::timeSeries::matrixFractionAt
(
    const point& x,
    const label celli,
    const scalar t,
    vector& gradAlpha
) const
{
    if (!twoPhase())
    {
        gradAlpha = Zero;
        return 1;
    }
    // The bracket [t_i, t_i+1] holding t and the weight of sample()
    const label i = bracket(t);
    const scalar t0 = times_[i].value();
    const scalar t1 = times_[i + 1].value();
    const scalar w = min(max((t - t0)/(t1 - t0), 0), 1);
    const label hint = sampler_->hintCell(celli);
    vector g0, g1;
    const scalar a0 = alphaLevel(i, i + 1).value(x, hint, g0);
    const scalar a1 = alphaLevel(i + 1, i).value(x, hint, g1);
    gradAlpha = (1 - w)*g0 + w*g1;
    return (1 - w)*a0 + w*a1;
}


// ************************************************************************* //
