/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::PassiveTracer

Description
    Particle tracing (dissertation 4.2, "Fiber matrix separation": the
    control test in which the segments are "traced using the flow field"):
    no hydrodynamic solve, the hinges are advected as material points and
    the chain follows them kinematically, length kept (docs/model.md
    "Passive tracer").

    The flow is sampled at both hinges of every segment, u_i and u_{i+1}.
    The segment turns with the material line between its hinges,
        w_i = p_i x (u_{i+1} - u_i)/l_i + (Omega_i . p_i) p_i,
    (Omega_i: the mean rotation rate of its two samples, the spin about the
    axis), so the relative hinge velocities are the flow's, less their
    stretching part along p_i, which the rigid segments cannot follow. The
    first hinge moves with
        v_1 = sum_i l_i (ubar_i - m_i)/L,
    ubar_i the mean flow velocity of segment i's hinges and m_i its midpoint
    velocity at v_1 = 0: the length-weighted mean midpoint velocity equals
    that of the flow. In a linear flow a straight fiber then moves with its
    centre as a material point and turns as an infinitely thin Jeffery
    fiber; a single segment's midpoint is advected exactly.

    Loads (contacts, walls) and bending do not act: a tracer has no
    resistance to turn a force into a velocity. resistance() is only there
    to complete the interface: a Stokes point drag 3 pi eta d at each
    sample, well posed if a caller does run the chain solve.

Usage
    PassiveTracer tracer;
    // FiberStepper recognises it and calls rates() instead of the solve
    PassiveTracer::rates(p, l, N, samples, v, w);

SourceFiles
    PassiveTracer.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_PassiveTracer_H
#define fiberCore_PassiveTracer_H

#include "hydrodynamics/HydrodynamicModel.H"

namespace fiberCore
{

class PassiveTracer
:
    public HydrodynamicModel
{
public:

    const char* name() const override
    {
        return "passiveTracer";
    }

    //- Two samples per segment: its start (s = 0) and end (s = l) hinge
    void layout
    (
        const double* l,
        int N,
        double d,
        SampleLayout& out
    ) const override;

    //- Stokes point drag at the samples (not used by the stepper)
    void resistance
    (
        const Vector3& p,
        double l,
        double L,
        double d,
        const double* s,
        const double* weight,
        int n,
        const FlowSample* flow,
        SegmentResistance& R
    ) const override;

    //- Kinematic rates of a chain of N segments (directions p, lengths l)
    //  from the samples of layout(): v[0] the first hinge's velocity (v[i]
    //  of the later segments their start hinges'), w[i] the angular
    //  velocities
    static void rates
    (
        const Vector3* p,
        const double* l,
        int N,
        const FlowSample* samples,
        Vector3* v,
        Vector3* w
    );
};

} // End namespace fiberCore

#endif
