/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::FiberStepper

Description
    One time step of all fibers (docs/model.md "Time integration"): per
    fiber sample the flow at the hydrodynamic model's points, assemble the
    chain system (hydrodynamics + SegmentLoads + hinge bending), solve it, and
    advance: p_i rotated by w_i dt (Rodrigues), x_1 moved by v_1 dt, hinges
    rebuilt x_{i+1} = x_i + l_i p_i (no stretching).

    Schemes (rates r = (v, w); without history, i.e. on a fiber's first
    step or after a split, AB2 takes an Euler step):
      - euler:            r_eff = r^n
      - adamsBashforth2:  r_eff = 3/2 r^n - 1/2 r^{n-1}
      - bdf2:             r_eff = a r_eff^{n-1} + b r(y^{n+1}, t + dt),
                          iterated (integrate/TimeIntegrator.H)
    Implicit bending (HingeBending::implicit): the hinge moments are taken
    at t + dt, linearised in w (chain/ChainSystem.H).
      - euler: one solve of (A - dt J) r = b_flow + b_bend.
      - adamsBashforth2 (IMEX): solve A r_f = b_flow + loads (kept as the
        history), extrapolate r_x = 3/2 r_f^n - 1/2 r_f^{n-1}, then solve
        (A - dt J) dr = b_bend + dt J r_x, r_eff = r_x + dr. Two solves,
        one flow sampling and assembly. Backward Euler on bending: second
        order for the flow-driven motion of stiff fibers, FIRST order in
        the bending dynamics of flexible ones (docs/core-chain.md).
    Explicit bending with AB2: the history is the full rate (second order).
    Explicit limits: Euler dt < 2/lambdaMax, AB2 1/lambdaMax
    (integrate/BendingStability.H).
    A PassiveTracer model (hydrodynamics/PassiveTracer.H) takes the rates
    from the advected hinges instead of a solve; loads and bending do not
    act on it.

    The rates used (r_eff) are written to FiberSet::v/w (friction uses
    them); the AB2 history to vHist/wHist.

Usage
    BeadChain hydro;
    StepperSettings set;            // AB2, implicit bending, block solver
    FiberStepper stepper(hydro, set, fibers.maxSegments());
    SolveStatus st = stepper.step(fibers, flow, t, dt, &loads);
    if (!st.ok()) { stepper.failedFiber(); st.message(); }

    \table
        Property        | Description                     | Default
        scheme          | euler, adamsBashforth2 or bdf2  | adamsBashforth2
        bending.active  | hinge springs on                | true
        bending.implicit| linearised into the solve       | true
        solver          | block or banded                 | block
        residualTol     | max constraint residual         | 1e-10
        planar          | 2-D planar mode (normal n)      | off
    \endtable

    Planar mode (settings.planar on, a one-cell-thick OpenFOAM mesh): every
    solve projects its loads (flow, SegmentLoads, hinge moments) and its
    rates (ChainSystem::planar), so v_i lies in the plane and w_i along its
    normal; the move then rotates each p_i about the normal and a fiber in
    the plane stays in it (docs/model.md "2-D planar mode").

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_FiberStepper_H
#define fiberCore_FiberStepper_H

#include "state/FiberSet.H"
#include "chain/ChainSystem.H"
#include "chain/SegmentLoads.H"
#include "bending/HingeBending.H"
#include "flow/FlowField.H"

namespace fiberCore
{

//- Time-integration scheme
enum class TimeScheme
{
    euler,
    adamsBashforth2,
    bdf2
};

class TimeIntegrator;

//- Everything the stepper needs besides the hydrodynamic model
struct StepperSettings
{
    //- Scheme for the rates (its built-in TimeIntegrator)
    TimeScheme scheme = TimeScheme::adamsBashforth2;

    //- The time integrator (not owned); null: the built-in one of scheme
    const TimeIntegrator* integrator = nullptr;

    //- Hinge springs on/off, explicit/implicit
    HingeBending bending;

    //- Chain-system solver
    ChainSolver solver = ChainSolver::block;

    //- Largest accepted non-dimensional constraint residual
    double residualTol = 1e-10;

    //- 2-D planar mode: the chain solve keeps forces in the plane, moments
    //  and angular velocities along its normal (geometry/PlanarMode.H);
    //  off by default
    PlanarMode planar;
};


class FiberStepper
{
public:

    //- Parts of the right-hand side a rate solve includes
    struct Parts
    {
        //- Flow (hydrodynamic driving) and SegmentLoads
        bool flow = true;

        //- Explicit hinge moments at the current shape
        bool bending = true;

        //- Implicit bending coefficient dt (0: explicit)
        double dtImplicit = 0;

        //- Optional: add dt J w to the moments for these angular
        //  velocities (local index), the IMEX correction
        const Vector3* wExtrapolated = nullptr;

        //- Implicit contacts (SegmentLoads::hasResponse): the loads and
        //  their linearised response (added to the resistance) in this
        //  solve, whatever flow says. With vExtrapolated (and
        //  wExtrapolated) the solve is for the correction dr to those
        //  rates: the loads less the response to them
        bool response = false;
        const Vector3* vExtrapolated = nullptr;
    };

    FiberStepper
    (
        const HydrodynamicModel& hydro,
        const StepperSettings& settings,
        int maxSegments = 64
    );

    const StepperSettings& settings() const
    {
        return settings_;
    }

    //- Solve the rates of fiber f at time t into v, w (local index,
    //  N_f entries each); loads may be null
    SolveStatus solveRates
    (
        const FiberSet& fibers,
        int f,
        const FlowField& flow,
        double t,
        const SegmentLoads* loads,
        const Parts& parts,
        Vector3* v,
        Vector3* w
    );

    //- Advance every fiber by dt; flow sampled at t. Stops at the first
    //  failed solve (failedFiber() says which); the status's iterations
    //  is the largest of the fibers' (iterated schemes: bdf2)
    SolveStatus step
    (
        FiberSet& fibers,
        const FlowField& flow,
        double t,
        double dt,
        const SegmentLoads* loads = nullptr
    );

    //- Advance fiber f only (the same as one iteration of step(); for a
    //  caller that must prepare the flow per fiber). On failure the
    //  fiber's hinges and directions are left unchanged (its v, w may not)
    //  and the status says why; constraintResidual is
    //  the largest of the step's solves
    SolveStatus stepFiber
    (
        FiberSet& fibers,
        int f,
        const FlowField& flow,
        double t,
        double dt,
        const SegmentLoads* loads = nullptr
    );

    //- Right-hand side (parts) and solve, on the fiber that the last
    //  solveRates assembled (a second solve with the same resistances)
    SolveStatus solveAssembled
    (
        const FiberSet& fibers,
        int f,
        const SegmentLoads* loads,
        const Parts& parts,
        Vector3* v,
        Vector3* w
    );

    //- Rates workspace of the time integrators, sized for the fiber of
    //  the current step
    struct Scratch
    {
        std::vector<Vector3> va, wa, vb, wb;

        //- BDF2Integrator: the iterate's rates, and the fiber's
        //  directions and hinges at the start of the step
        std::vector<Vector3> vc, wc, p0, x0;
    };

    Scratch& scratch()
    {
        return scratch_;
    }

    //- Move fiber f by dt at its rates v, w: rotate the directions, move
    //  the first hinge, rebuild the others
    static void move(FiberSet& fibers, int f, double dt);

    //- Fiber of the last failure (-1: none)
    int failedFiber() const
    {
        return failedFiber_;
    }

    //- Largest constraint residual of the last step()
    double maxConstraintResidual() const
    {
        return maxResidual_;
    }

    //- The flow samples of the last assembled fiber, and where they are
    //  (the hydrodynamic model's layout: arc lengths from each segment's
    //  start hinge)
    const std::vector<FlowSample>& samples() const
    {
        return samples_;
    }

    const SampleLayout& layout() const
    {
        return layout_;
    }

    //- The time integrator in use
    const TimeIntegrator& integrator() const
    {
        return integrator_;
    }

    //- The chain system (its last solution)
    const ChainSystem& system() const
    {
        return sys_;
    }

private:

    const HydrodynamicModel& hydro_;
    StepperSettings settings_;
    ChainSystem sys_;
    int failedFiber_ = -1;
    double maxResidual_ = 0;

    // Workspace
    SampleLayout layout_;
    std::vector<Vector3> points_;
    std::vector<FlowSample> samples_;
    Scratch scratch_;
    const TimeIntegrator& integrator_;

    //- Flow part of the resistance of the assembled fiber
    std::vector<Vector3> fF_, fT_;

    //- The hydrodynamic resistance matrices while a contact response is
    //  added to sys_.R (restored after that solve)
    std::vector<SegmentResistance> Rh_;
    double etaRef_ = 1;

    //- The model is a PassiveTracer: kinematic rates, no solve
    bool passive_ = false;

    //- Rates of a passive tracer from the assembled samples
    SolveStatus kinematicRates(int N, const Parts& parts, Vector3* v,
        Vector3* w) const;

    void reserve(int N);

    //- Segment i (global k0 + i) of the assembled fiber: the loads and
    //  their response into sys_ (Parts::response)
    void addResponse(const SegmentLoads& loads, int k0, int i,
        const Parts& parts);

    //- Sample the flow and fill sys_ with fiber f's resistances
    void assemble(const FiberSet& fibers, int f, const FlowField& flow,
        double t);

};

} // End namespace fiberCore

#endif
