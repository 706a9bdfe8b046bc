/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "integrate/FiberStepper.H"
#include "integrate/Rotation.H"
#include "bending/HingeLaw.H"
#include "integrate/TimeIntegrator.H"
#include "hydrodynamics/PassiveTracer.H"
#include <algorithm>
#include <stdexcept>

namespace fiberCore
{

FiberStepper::FiberStepper
(
    const HydrodynamicModel& hydro,
    const StepperSettings& settings,
    int maxSegments
)
:
    hydro_(hydro),
    settings_(settings),
    sys_(maxSegments, settings.solver),
    integrator_
    (
        settings.integrator
      ? *settings.integrator : TimeIntegrator::builtIn(settings.scheme)
    )
{
    sys_.residualTol = settings.residualTol;
    sys_.planar = settings.planar;
    passive_ = dynamic_cast<const PassiveTracer*>(&hydro) != nullptr;
    reserve(maxSegments);
}


void FiberStepper::reserve(int N)
{
    sys_.reserve(N);
    if (int(fF_.size()) < N)
    {
        scratch_.va.resize(N);
        scratch_.wa.resize(N);
        scratch_.vb.resize(N);
        scratch_.wb.resize(N);
        scratch_.vc.resize(N);
        scratch_.wc.resize(N);
        scratch_.p0.resize(N);
        scratch_.x0.resize(N + 1);
        fF_.resize(N);
        fT_.resize(N);
        Rh_.resize(N);
    }
}


void FiberStepper::assemble
(
    const FiberSet& fibers,
    int f,
    const FlowField& flow,
    double t
)
{
    const int N = fibers.nSegments(f);
    const int k0 = fibers.segBegin(f);
    const int h0 = fibers.hingeBegin(f);
    const double d = fibers.material[f].d;
    const double L = fibers.contourLength(f);
    reserve(N);

    // Flow samples at the model's points
    hydro_.layout(&fibers.l[k0], N, d, layout_);
    const int ns = layout_.nSamples();
    points_.resize(ns);
    samples_.resize(ns);
    for (int i = 0; i < N; ++i)
    {
        for (int q = layout_.begin[i]; q < layout_.begin[i + 1]; ++q)
        {
            points_[q] = fibers.x[h0 + i] + layout_.s[q]*fibers.p[k0 + i];
        }
    }
    flow.sample(points_.data(), ns, t, samples_.data());
    etaRef_ = 0;
    for (int q = 0; q < ns; ++q)
    {
        etaRef_ += samples_[q].eta;
    }
    etaRef_ /= ns;

    for (int i = 0; i < N; ++i)
    {
        const int q0 = layout_.begin[i];
        sys_.p[i] = fibers.p[k0 + i];
        sys_.l[i] = fibers.l[k0 + i];
        hydro_.resistance(fibers.p[k0 + i], fibers.l[k0 + i], L, d,
            &layout_.s[q0], &layout_.weight[q0], layout_.begin[i + 1] - q0,
            &samples_[q0], sys_.R[i]);
        fF_[i] = sys_.R[i].fF;
        fT_[i] = sys_.R[i].fT;
    }
}


SolveStatus FiberStepper::solveAssembled
(
    const FiberSet& fibers,
    int f,
    const SegmentLoads* loads,
    const Parts& parts,
    Vector3* v,
    Vector3* w
)
{
    const int N = fibers.nSegments(f);
    const int k0 = fibers.segBegin(f);
    const FiberMaterial& mat = fibers.material[f];
    if (passive_)
    {
        return kinematicRates(N, parts, v, w);
    }

    for (int i = 0; i < N; ++i)
    {
        sys_.R[i].fF = parts.flow ? fF_[i] : Vector3::Zero();
        sys_.R[i].fT = parts.flow ? fT_[i] : Vector3::Zero();
        if (parts.response && loads && loads->hasResponse())
        {
            addResponse(*loads, k0, i, parts);
        }
        else if (parts.flow && loads && !loads->hasResponse())
        {
            sys_.Fc[i] = loads->force[k0 + i];
            sys_.Tc[i] = loads->torque[k0 + i];
        }
        else
        {
            sys_.Fc[i].setZero();
            sys_.Tc[i].setZero();
        }
        sys_.M[i].setZero();
        sys_.c[i] = 0;
    }

    // Hinge springs
    if (settings_.bending.active)
    {
        const HingeLaw& law = settings_.bending.law
            ? *settings_.bending.law : LinearHinge::instance();
        for (int i = 1; i < N; ++i)
        {
            const Vector3& pm = fibers.p[k0 + i - 1];
            const Vector3& pi = fibers.p[k0 + i];
            const double kh = law.stiffness
            (
                mat, fibers.l[k0 + i - 1], fibers.l[k0 + i], pm, pi
            );
            if (parts.bending)
            {
                sys_.M[i] = kh*pi.cross(pm);
            }
            sys_.c[i] = parts.dtImplicit*kh;
            if (parts.wExtrapolated && sys_.c[i] != 0)
            {
                const Vector3* wx = parts.wExtrapolated;
                sys_.M[i] -= sys_.c[i]
                    *(bendingProjector(pm, pi)*(wx[i] - wx[i - 1]));
            }
        }
    }

    const SolveStatus st = sys_.solve(N, etaRef_, 0.5*mat.d);
    for (int i = 0; i < N; ++i)
    {
        v[i] = sys_.v[i];
        w[i] = sys_.w[i];
    }
    if (parts.response && loads && loads->hasResponse())
    {
        // The next solve of this assembly has the hydrodynamic resistance
        for (int i = 0; i < N; ++i)
        {
            sys_.R[i].Rvv = Rh_[i].Rvv;
            sys_.R[i].Rvw = Rh_[i].Rvw;
            sys_.R[i].Rwv = Rh_[i].Rwv;
            sys_.R[i].Rww = Rh_[i].Rww;
        }
    }
    return st;
}


SolveStatus FiberStepper::kinematicRates
(
    const int N,
    const Parts& parts,
    Vector3* v,
    Vector3* w
) const
{
    // Passive tracer: the flow part is the advection, every other part
    // (bending, loads) is zero
    if (parts.flow)
    {
        PassiveTracer::rates
        (
            sys_.p.data(), sys_.l.data(), N, samples_.data(), v, w
        );
    }
    else
    {
        std::fill(v, v + N, Vector3::Zero());
        std::fill(w, w + N, Vector3::Zero());
    }
    return SolveStatus();
}


void FiberStepper::addResponse
(
    const SegmentLoads& loads,
    const int k0,
    const int i,
    const Parts& parts
)
{
    const int k = k0 + i;
    SegmentResistance& R = sys_.R[i];
    Rh_[i] = R;
    R.Rvv += loads.Rvv[k];
    R.Rvw += loads.Rvw[k];
    R.Rwv += loads.Rwv[k];
    R.Rww += loads.Rww[k];
    sys_.Fc[i] = loads.force[k];
    sys_.Tc[i] = loads.torque[k];
    if (parts.vExtrapolated)
    {
        // Solve for dr = r - r_x: the response to r_x moves to the loads
        const Vector3& vx = parts.vExtrapolated[i];
        const Vector3& wx = parts.wExtrapolated[i];
        sys_.Fc[i] -= loads.Rvv[k]*vx + loads.Rvw[k]*wx;
        sys_.Tc[i] -= loads.Rwv[k]*vx + loads.Rww[k]*wx;
    }
}


SolveStatus FiberStepper::solveRates
(
    const FiberSet& fibers,
    int f,
    const FlowField& flow,
    double t,
    const SegmentLoads* loads,
    const Parts& parts,
    Vector3* v,
    Vector3* w
)
{
    assemble(fibers, f, flow, t);
    return solveAssembled(fibers, f, loads, parts, v, w);
}


SolveStatus FiberStepper::step
(
    FiberSet& fibers,
    const FlowField& flow,
    double t,
    double dt,
    const SegmentLoads* loads
)
{
    failedFiber_ = -1;
    double maxRes = 0;
    int maxIter = 0;
    SolveStatus last;
    for (int f = 0; f < fibers.nFibers(); ++f)
    {
        last = stepFiber(fibers, f, flow, t, dt, loads);
        maxRes = std::max(maxRes, last.constraintResidual);
        maxIter = std::max(maxIter, last.iterations);
        if (!last.ok())
        {
            failedFiber_ = f;
            break;
        }
    }
    maxResidual_ = maxRes;
    last.constraintResidual = maxRes;
    last.iterations = maxIter;
    return last;
}


SolveStatus FiberStepper::stepFiber
(
    FiberSet& fibers,
    int f,
    const FlowField& flow,
    double t,
    double dt,
    const SegmentLoads* loads
)
{
    if (loads && (int(loads->force.size()) < fibers.nSegments()
        || int(loads->torque.size()) < fibers.nSegments()))
    {
        throw std::invalid_argument("FiberStepper::step: SegmentLoads not "
            "sized for all segments (call reset(nSegments()))");
    }
    reserve(fibers.nSegments(f));
    return integrator_.advance(*this, fibers, f, flow, t, dt, loads);
}


void FiberStepper::move(FiberSet& fibers, int f, double dt)
{
    const int N = fibers.nSegments(f);
    const int k0 = fibers.segBegin(f);
    const int h0 = fibers.hingeBegin(f);
    fibers.x[h0] += dt*fibers.v[k0];
    for (int i = 0; i < N; ++i)
    {
        // Renormalised: Rodrigues keeps |p| only to round-off per step, and
        // that drifts (|p|^2 - 1 = 1e-12 after 4e3 steps, measured), which
        // stretches the fiber and makes a restart (that reads directions
        // as unit vectors) differ from the uninterrupted run
        Vector3& p = fibers.p[k0 + i];
        p = rotate(p, dt*fibers.w[k0 + i]);
        p /= p.norm();
    }
    fibers.rebuildHinges(f);
}

} // End namespace fiberCore
