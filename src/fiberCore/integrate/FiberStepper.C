/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "integrate/FiberStepper.H"
#include "integrate/Rotation.H"
#include <algorithm>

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
    sys_(maxSegments, settings.solver)
{
    sys_.residualTol = settings.residualTol;
    reserve(maxSegments);
}


void FiberStepper::reserve(int N)
{
    sys_.reserve(N);
    if (int(va_.size()) < N)
    {
        va_.resize(N); wa_.resize(N); vb_.resize(N); wb_.resize(N);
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
    const int N = fibers.nSegments(f);
    const int k0 = fibers.segBegin(f);
    const int h0 = fibers.hingeBegin(f);
    const FiberMaterial& mat = fibers.material[f];
    const double d = mat.d;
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
    double etaRef = 0;
    for (int q = 0; q < ns; ++q)
    {
        etaRef += samples_[q].eta;
    }
    etaRef /= ns;

    // Segment terms
    for (int i = 0; i < N; ++i)
    {
        const int q0 = layout_.begin[i];
        sys_.p[i] = fibers.p[k0 + i];
        sys_.l[i] = fibers.l[k0 + i];
        hydro_.resistance(fibers.p[k0 + i], fibers.l[k0 + i], L, d,
            &layout_.s[q0], &layout_.weight[q0], layout_.begin[i + 1] - q0,
            &samples_[q0], sys_.R[i]);
        if (!parts.flow)
        {
            sys_.R[i].fF.setZero();
            sys_.R[i].fT.setZero();
        }
        if (parts.flow && loads)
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
        const double EI = mat.E*mat.areaMoment();
        for (int i = 1; i < N; ++i)
        {
            const Vector3& pm = fibers.p[k0 + i - 1];
            const Vector3& pi = fibers.p[k0 + i];
            const double kh = EI/(0.5*(fibers.l[k0 + i - 1] + fibers.l[k0 + i]))
                *thetaOverSin(pm, pi, nullptr);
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

    const SolveStatus st = sys_.solve(N, etaRef, 0.5*d);
    for (int i = 0; i < N; ++i)
    {
        v[i] = sys_.v[i];
        w[i] = sys_.w[i];
    }
    return st;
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
    maxResidual_ = 0;
    SolveStatus last;
    const bool ab2 = settings_.scheme == TimeScheme::adamsBashforth2;
    const bool bend = settings_.bending.active;
    const bool implicit = bend && settings_.bending.implicit;

    for (int f = 0; f < fibers.nFibers(); ++f)
    {
        const int N = fibers.nSegments(f);
        const int k0 = fibers.segBegin(f);
        const bool hist = ab2 && fibers.hasHistory[f];
        reserve(N);
        Vector3* v = &fibers.v[k0];
        Vector3* w = &fibers.w[k0];
        Vector3* vh = &fibers.vHist[k0];
        Vector3* wh = &fibers.wHist[k0];

        Parts parts;
        SolveStatus st;
        if (!ab2 || !implicit)
        {
            // One solve with everything in (Euler explicit/implicit, AB2
            // explicit); the AB2 history is the full rate
            parts.dtImplicit = implicit ? dt : 0;
            st = solveRates(fibers, f, flow, t, loads, parts, va_.data(),
                wa_.data());
            for (int i = 0; i < N; ++i)
            {
                v[i] = hist ? Vector3(1.5*va_[i] - 0.5*vh[i]) : va_[i];
                w[i] = hist ? Vector3(1.5*wa_[i] - 0.5*wh[i]) : wa_[i];
            }
            if (ab2)
            {
                std::copy(va_.begin(), va_.begin() + N, vh);
                std::copy(wa_.begin(), wa_.begin() + N, wh);
            }
        }
        else
        {
            // IMEX: AB2 on flow + loads, backward Euler on bending
            parts.bending = false;
            st = solveRates(fibers, f, flow, t, loads, parts, va_.data(),
                wa_.data());
            if (st.ok())
            {
                for (int i = 0; i < N; ++i)
                {
                    vb_[i] = hist ? Vector3(1.5*va_[i] - 0.5*vh[i]) : va_[i];
                    wb_[i] = hist ? Vector3(1.5*wa_[i] - 0.5*wh[i]) : wa_[i];
                }
                Parts pb;
                pb.flow = false;
                pb.dtImplicit = dt;
                pb.wExtrapolated = wb_.data();
                const SolveStatus st2 = solveRates(fibers, f, flow, t,
                    nullptr, pb, v, w);
                maxResidual_ = std::max(maxResidual_, st.constraintResidual);
                st = st2;
                for (int i = 0; i < N; ++i)
                {
                    v[i] += vb_[i];
                    w[i] += wb_[i];
                }
                std::copy(va_.begin(), va_.begin() + N, vh);
                std::copy(wa_.begin(), wa_.begin() + N, wh);
            }
        }
        maxResidual_ = std::max(maxResidual_, st.constraintResidual);
        if (!st.ok())
        {
            failedFiber_ = f;
            return st;
        }
        last = st;
        if (ab2)
        {
            fibers.hasHistory[f] = 1;
        }

        // Advance: rotate directions, move the first hinge, rebuild
        const int h0 = fibers.hingeBegin(f);
        fibers.x[h0] += dt*v[0];
        for (int i = 0; i < N; ++i)
        {
            fibers.p[k0 + i] = rotate(fibers.p[k0 + i], dt*w[i]);
        }
        fibers.rebuildHinges(f);
    }
    last.constraintResidual = maxResidual_;
    return last;
}

} // End namespace fiberCore
