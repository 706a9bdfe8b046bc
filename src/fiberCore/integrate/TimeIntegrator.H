/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::TimeIntegrator

Description
    The time scheme of a fiber step: which rate solves the step makes
    (through FiberStepper::solveRates and solveAssembled), how it combines
    them with the history into the step's rates v, w, and the move
    (FiberStepper::move). A new scheme is a new class; the stepper calls
    advance() once per fiber and step (docs/model.md "Time integration").

    EulerIntegrator: r = r^n from one solve with everything in (implicit
    bending: backward Euler on the hinge moments in the same solve).

    AdamsBashforth2Integrator: r = 3/2 r^n - 1/2 r^{n-1} (Euler on a
    fiber's first step, which has no history); after a step of another
    length (FiberSet::dtHist, ratio q = dt/dtHist) the variable-step form
    r = (1 + q/2) r^n - (q/2) r^{n-1}, second order for any q. With implicit bending,
    IMEX: AB2 on flow and loads, backward Euler on bending, in a second
    solve with the same resistance matrix.

Usage
    StepperSettings s;
    s.integrator = &myScheme;   // null: the built-in one of s.scheme

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_TimeIntegrator_H
#define fiberCore_TimeIntegrator_H

#include "integrate/FiberStepper.H"

namespace fiberCore
{

class TimeIntegrator
{
public:

    virtual ~TimeIntegrator() = default;

    //- Advance fiber f of fibers from t by dt with the stepper's solves.
    //  On failure the hinges and directions are left unchanged
    virtual SolveStatus advance
    (
        FiberStepper& stepper,
        FiberSet& fibers,
        int f,
        const FlowField& flow,
        double t,
        double dt,
        const SegmentLoads* loads
    ) const = 0;

    //- Stability interval on the negative real axis, in units of
    //  rate x dt: a mode decaying at the rate lambda is stable for
    //  lambda dt < stabilityRadius() (Euler 2, AB2 1)
    virtual double stabilityRadius() const = 0;

    //- The built-in integrator of a scheme
    static const TimeIntegrator& builtIn(TimeScheme scheme);

protected:

    //- One solve with flow, loads and bending in; v, w = beta0 r +
    //  beta1 r_hist (the rates are left in the stepper's scratch va, wa)
    static SolveStatus oneSolve
    (
        FiberStepper& stepper,
        FiberSet& fibers,
        int f,
        const FlowField& flow,
        double t,
        double dt,
        const SegmentLoads* loads,
        double beta0,
        double beta1
    );
};


class EulerIntegrator
:
    public TimeIntegrator
{
public:

    double stabilityRadius() const override
    {
        return 2;
    }

    SolveStatus advance
    (
        FiberStepper& stepper,
        FiberSet& fibers,
        int f,
        const FlowField& flow,
        double t,
        double dt,
        const SegmentLoads* loads
    ) const override;
};


class AdamsBashforth2Integrator
:
    public TimeIntegrator
{
    //- IMEX: the flow and loads solve, then the implicit bending solve
    static SolveStatus imex
    (
        FiberStepper& stepper,
        FiberSet& fibers,
        int f,
        const FlowField& flow,
        double t,
        double dt,
        const SegmentLoads* loads,
        double beta0,
        double beta1
    );

public:

    double stabilityRadius() const override
    {
        return 1;
    }

    SolveStatus advance
    (
        FiberStepper& stepper,
        FiberSet& fibers,
        int f,
        const FlowField& flow,
        double t,
        double dt,
        const SegmentLoads* loads
    ) const override;
};

} // End namespace fiberCore

#endif
