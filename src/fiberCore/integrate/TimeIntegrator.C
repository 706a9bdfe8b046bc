/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "integrate/TimeIntegrator.H"
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace fiberCore
{

const TimeIntegrator& TimeIntegrator::builtIn(const TimeScheme scheme)
{
    static const EulerIntegrator euler;
    static const AdamsBashforth2Integrator ab2;
    static const BDF2Integrator bdf2;
    if (scheme == TimeScheme::euler)
    {
        return euler;
    }
    if (scheme == TimeScheme::bdf2)
    {
        return bdf2;
    }
    return ab2;
}


SolveStatus TimeIntegrator::oneSolve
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
)
{
    const HingeBending& bending = stepper.settings().bending;
    FiberStepper::Scratch& sc = stepper.scratch();
    const int N = fibers.nSegments(f);
    const int k0 = fibers.segBegin(f);

    FiberStepper::Parts parts;
    parts.dtImplicit = bending.active && bending.implicit ? dt : 0;
    parts.response = loads && loads->hasResponse();
    const SolveStatus st = stepper.solveRates(fibers, f, flow, t, loads,
        parts, sc.va.data(), sc.wa.data());
    if (!st.ok())
    {
        return st;
    }
    for (int i = 0; i < N; ++i)
    {
        fibers.v[k0 + i] = beta0*sc.va[i] + beta1*fibers.vHist[k0 + i];
        fibers.w[k0 + i] = beta0*sc.wa[i] + beta1*fibers.wHist[k0 + i];
    }
    return st;
}


SolveStatus EulerIntegrator::advance
(
    FiberStepper& stepper,
    FiberSet& fibers,
    int f,
    const FlowField& flow,
    double t,
    double dt,
    const SegmentLoads* loads
) const
{
    const SolveStatus st =
        oneSolve(stepper, fibers, f, flow, t, dt, loads, 1.0, 0.0);
    if (st.ok())
    {
        FiberStepper::move(fibers, f, dt);
    }
    return st;
}


SolveStatus AdamsBashforth2Integrator::imex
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
)
{
    FiberStepper::Scratch& sc = stepper.scratch();
    const int N = fibers.nSegments(f);
    const int k0 = fibers.segBegin(f);
    Vector3* v = &fibers.v[k0];
    Vector3* w = &fibers.w[k0];

    // AB2 on flow + loads (implicit contacts: on the flow, and on explicit
    // bending)
    const HingeBending& bending = stepper.settings().bending;
    const bool bendImplicit = bending.active && bending.implicit;
    const bool response = loads && loads->hasResponse();
    FiberStepper::Parts parts;
    parts.bending = !bendImplicit;
    SolveStatus st = stepper.solveRates(fibers, f, flow, t, loads, parts,
        sc.va.data(), sc.wa.data());
    const double maxRes = st.constraintResidual;
    if (!st.ok())
    {
        return st;
    }
    for (int i = 0; i < N; ++i)
    {
        sc.vb[i] = beta0*sc.va[i] + beta1*fibers.vHist[k0 + i];
        sc.wb[i] = beta0*sc.wa[i] + beta1*fibers.wHist[k0 + i];
    }

    // Backward Euler on bending, the same resistance matrix:
    // (A - dt J) dr = b_bend + dt J r_x; implicit contacts also backward
    // Euler: (A - dt J + R_c) dr = ... + F_c - R_c r_x
    FiberStepper::Parts pb;
    pb.flow = false;
    pb.bending = bendImplicit;
    pb.dtImplicit = bendImplicit ? dt : 0;
    pb.wExtrapolated = sc.wb.data();
    pb.response = response;
    pb.vExtrapolated = response ? sc.vb.data() : nullptr;
    st = stepper.solveAssembled(fibers, f, response ? loads : nullptr, pb,
        v, w);
    st.constraintResidual = std::max(maxRes, st.constraintResidual);
    if (!st.ok())
    {
        return st;
    }
    for (int i = 0; i < N; ++i)
    {
        v[i] += sc.vb[i];
        w[i] += sc.wb[i];
    }
    return st;
}


SolveStatus AdamsBashforth2Integrator::advance
(
    FiberStepper& stepper,
    FiberSet& fibers,
    int f,
    const FlowField& flow,
    double t,
    double dt,
    const SegmentLoads* loads
) const
{
    const HingeBending& bending = stepper.settings().bending;
    const int N = fibers.nSegments(f);
    const int k0 = fibers.segBegin(f);

    // r_eff = beta0 r^n + beta1 r^{n-1}; without history: Euler. A step
    // dt after a step dtHist (ratio q = dt/dtHist): the line through the
    // two rates, integrated over the new step, beta0 = 1 + q/2,
    // beta1 = -q/2 (1.5 and -0.5 when q = 1, also for dtHist 0: unknown)
    const bool hist = fibers.hasHistory[f];
    const double dtPrev = fibers.dtHist[f];
    const double q = dtPrev > 0 ? dt/dtPrev : 1.0;
    const double beta0 = hist ? (q == 1.0 ? 1.5 : 1.0 + 0.5*q) : 1.0;
    const double beta1 = hist ? (q == 1.0 ? -0.5 : -0.5*q) : 0.0;

    // (implicit contacts: backward Euler in the IMEX step's second solve)
    const bool response = loads && loads->hasResponse();
    const SolveStatus st = (bending.active && bending.implicit) || response
        ? imex(stepper, fibers, f, flow, t, dt, loads, beta0, beta1)
        : oneSolve(stepper, fibers, f, flow, t, dt, loads, beta0, beta1);
    if (!st.ok())
    {
        return st;
    }

    // The history: this step's full rate (the AB2 part of the IMEX step)
    const FiberStepper::Scratch& sc = stepper.scratch();
    std::copy(sc.va.begin(), sc.va.begin() + N, &fibers.vHist[k0]);
    std::copy(sc.wa.begin(), sc.wa.begin() + N, &fibers.wHist[k0]);
    fibers.hasHistory[f] = 1;
    fibers.dtHist[f] = dt;

    FiberStepper::move(fibers, f, dt);
    return st;
}


BDF2Integrator::BDF2Integrator(const double tolerance, const int maxIterations)
:
    tolerance_(tolerance),
    maxIterations_(maxIterations)
{
    if (!(tolerance > 0) || maxIterations < 1)
    {
        throw std::invalid_argument("BDF2Integrator: tolerance must be > 0 "
            "and maxIterations >= 1");
    }
}


void BDF2Integrator::coefficients
(
    const bool history,
    const double dt,
    const double dtHist,
    double& a,
    double& b
)
{
    if (!history)
    {
        a = 0;
        b = 1;
        return;
    }
    // omega = dt/dtHist (1 when dtHist is unknown, 0)
    const double om = dtHist > 0 ? dt/dtHist : 1.0;
    a = om/(1 + 2*om);
    b = (1 + om)/(1 + 2*om);
}


SolveStatus BDF2Integrator::iterate
(
    FiberStepper& stepper,
    FiberSet& fibers,
    int f,
    const FlowField& flow,
    double t,
    double dt,
    const SegmentLoads* loads,
    bool hist
) const
{
    FiberStepper::Scratch& sc = stepper.scratch();
    const int N = fibers.nSegments(f);
    const int k0 = fibers.segBegin(f);
    const int h0 = fibers.hingeBegin(f);
    double a, b;
    coefficients(hist, dt, fibers.dtHist[f], a, b);

    // y^n, restored after every trial move
    std::copy(&fibers.p[k0], &fibers.p[k0] + N, sc.p0.begin());
    std::copy(&fibers.x[h0], &fibers.x[h0] + N + 1, sc.x0.begin());
    const auto restore = [&]()
    {
        std::copy(sc.p0.begin(), sc.p0.begin() + N, &fibers.p[k0]);
        std::copy(sc.x0.begin(), sc.x0.begin() + N + 1, &fibers.x[h0]);
    };
    // r_eff^{n-1} (the history), zero without one
    const auto vPrev = [&](int i) -> Vector3
    {
        return hist ? Vector3(fibers.vHist[k0 + i]) : Vector3::Zero();
    };
    const auto wPrev = [&](int i) -> Vector3
    {
        return hist ? Vector3(fibers.wHist[k0 + i]) : Vector3::Zero();
    };

    // First iterate: the last step's rates. The moments at the new state
    // are linearised about the iterate (whatever bending.implicit says:
    // without J the iteration of a stiff fiber would not contract)
    for (int i = 0; i < N; ++i)
    {
        sc.vc[i] = vPrev(i);
        sc.wc[i] = wPrev(i);
    }
    FiberStepper::Parts parts;
    const bool bend = stepper.settings().bending.active;
    parts.dtImplicit = bend ? b*dt : 0;
    parts.wExtrapolated = bend ? sc.wb.data() : nullptr;
    parts.response = loads && loads->hasResponse();

    SolveStatus st;
    double maxRes = 0;
    double change = 0;
    int k = 0;
    bool converged = false;
    while (!converged && k < maxIterations_)
    {
        ++k;
        for (int i = 0; i < N; ++i)
        {
            fibers.v[k0 + i] = sc.vc[i];
            fibers.w[k0 + i] = sc.wc[i];
            // Moments M(y^(k)) + b dt J (r - r_x), exact at the fixed
            // point r = r_x = (r_eff^(k) - a r_eff^{n-1})/b; Parts adds
            // dt J wExtrapolated, so wExtrapolated = -r_x
            sc.wb[i] = (a*wPrev(i) - sc.wc[i])/b;
        }
        FiberStepper::move(fibers, f, dt);
        st = stepper.solveRates(fibers, f, flow, t + dt, loads, parts,
            sc.va.data(), sc.wa.data());
        restore();
        maxRes = std::max(maxRes, st.constraintResidual);
        if (!st.ok())
        {
            st.iterations = k;
            return st;
        }
        change = 0;
        for (int i = 0; i < N; ++i)
        {
            const Vector3 vn = a*vPrev(i) + b*sc.va[i];
            const Vector3 wn = a*wPrev(i) + b*sc.wa[i];
            change = std::max(change, dt*(wn - sc.wc[i]).norm());
            change = std::max(change,
                dt*(vn - sc.vc[i]).norm()/fibers.l[k0 + i]);
            sc.vc[i] = vn;
            sc.wc[i] = wn;
        }
        if (!std::isfinite(change))
        {
            st.code = SolveCode::nonFinite;
            break;
        }
        converged = change <= tolerance_;
    }
    st.constraintResidual = maxRes;
    st.iterations = k;
    st.iterationChange = change;
    if (!converged && st.ok())
    {
        st.code = SolveCode::notConverged;
    }
    return st;
}


SolveStatus BDF2Integrator::advance
(
    FiberStepper& stepper,
    FiberSet& fibers,
    int f,
    const FlowField& flow,
    double t,
    double dt,
    const SegmentLoads* loads
) const
{
    FiberStepper::Scratch& sc = stepper.scratch();
    const int N = fibers.nSegments(f);
    const int k0 = fibers.segBegin(f);
    const int h0 = fibers.hingeBegin(f);
    const auto useRates = [&](double h)
    {
        std::copy(sc.vc.begin(), sc.vc.begin() + N, &fibers.v[k0]);
        std::copy(sc.wc.begin(), sc.wc.begin() + N, &fibers.w[k0]);
        FiberStepper::move(fibers, f, h);
    };
    SolveStatus st;
    if (fibers.hasHistory[f])
    {
        st = iterate(stepper, fibers, f, flow, t, dt, loads, true);
        if (!st.ok())
        {
            return st;
        }
        useRates(dt);
    }
    else
    {
        // Start-up (first step, after a split): two backward-Euler half
        // steps. The first absorbs an unresolved stiff transient of the
        // start shape; the history is the rate of the second, free of that
        // jump (with a one-step start the a = 1/3 memory repeats the rigid
        // motion the jump carried: 1.45 times IMEX's error on the bent 3-D
        // chain at dt Lambda_max 1800, measured). Its O(dt) offset from
        // the rate at mid-step decays by 1/3 per step: second order
        const std::vector<Vector3> p0(&fibers.p[k0], &fibers.p[k0] + N);
        const std::vector<Vector3> x0(&fibers.x[h0], &fibers.x[h0] + N + 1);
        st = iterate(stepper, fibers, f, flow, t, 0.5*dt, loads, false);
        if (!st.ok())
        {
            return st;
        }
        useRates(0.5*dt);
        SolveStatus st2 =
            iterate(stepper, fibers, f, flow, t + 0.5*dt, 0.5*dt, loads, false);
        st2.iterations += st.iterations;
        st2.constraintResidual =
            std::max(st.constraintResidual, st2.constraintResidual);
        st = st2;
        if (!st.ok())
        {
            std::copy(p0.begin(), p0.end(), &fibers.p[k0]);
            std::copy(x0.begin(), x0.end(), &fibers.x[h0]);
            return st;
        }
        useRates(0.5*dt);
    }
    std::copy(sc.vc.begin(), sc.vc.begin() + N, &fibers.vHist[k0]);
    std::copy(sc.wc.begin(), sc.wc.begin() + N, &fibers.wHist[k0]);
    fibers.hasHistory[f] = 1;
    fibers.dtHist[f] = dt;
    return st;
}

} // End namespace fiberCore
