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

    BDF2Integrator: second-order backward differentiation on every rate,
    flow and bending alike, the rates taken at the new state (docs/
    core-chain.md "Time integration"). In the rate form of the moving
    chain (y^{n+1} = move(y^n, dt r_eff)), with omega = dt/dtHist,
        r_eff = a r_eff^{n-1} + b r(y^{n+1}, t + dt),
        a = omega/(1 + 2 omega),  b = (1 + omega)/(1 + 2 omega),
    which is the variable-step BDF2 (for y' = f: y^{n+1} - y^n -
    omega^2/(1 + 2 omega) (y^n - y^{n-1}) = b dt f^{n+1}; a = 1/3,
    b = 2/3 at a constant step); the first step of a fiber (no history, or
    after a split) is two backward-Euler half steps (a = 0, b = 1), whose
    second rate is the history. r(y^{n+1}) is the
    chain solve (flow sampled at the moved points at t + dt, the exact
    hinge moments there), so the step is an implicit equation in r_eff;
    it is iterated from r_eff^{n-1} with the linearised bending J of the
    iterate as the iteration matrix (each iteration: move, sample,
    assemble, one solve of (A - b dt J) r = b_flow + M + b dt J r_x,
    r_x = (r_eff^(k) - a r_eff^{n-1})/b) until the change of the step's
    rotations and hinge displacements, dt |dw_i| and dt |dv_i|/l_i, is at
    most tolerance [rad]; no convergence in maxIterations:
    SolveCode::notConverged. A-stable and L-stable (a stiff mode's
    amplification goes to 0 as dt lambda grows), second order in the bending dynamics and in
    the flow-driven motion. The history is r_eff itself. SegmentLoads
    enter as given at t (first order in them, as in Euler).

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


class BDF2Integrator
:
    public TimeIntegrator
{
    //- Largest accepted change between two iterates [rad]
    double tolerance_;

    //- Iterations (solves) allowed per step
    int maxIterations_;

    //- The converged rates r_eff of one step from t by dt (history: the
    //  BDF2 step; none: backward Euler) into the stepper's scratch vc, wc;
    //  the fiber is left as it was
    SolveStatus iterate
    (
        FiberStepper& stepper,
        FiberSet& fibers,
        int f,
        const FlowField& flow,
        double t,
        double dt,
        const SegmentLoads* loads,
        bool history
    ) const;

public:

    explicit BDF2Integrator(double tolerance = 1e-10, int maxIterations = 50);

    double tolerance() const
    {
        return tolerance_;
    }

    int maxIterations() const
    {
        return maxIterations_;
    }

    //- A-stable: no explicit limit (a large number, not inf, for callers
    //  that divide by lambda)
    double stabilityRadius() const override
    {
        return 1e30;
    }

    //- Variable-step coefficients of r_eff = a r_eff^{n-1} + b r^{n+1}
    //  (no history: backward Euler, a = 0, b = 1)
    static void coefficients(bool history, double dt, double dtHist,
        double& a, double& b);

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
