/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::SegmentLoads

Description
    External loads on segments, indexed by global segment index: the sum of
    the contact (excluded-volume, friction, wall) forces F^c_ik on each
    segment and their moment about the segment's start hinge x_i,
    sum_k r_ik x F^c_ik (docs/model.md "Unknowns and balance equations").
    Contact models add into it; the chain solve reads it.

    Linearised response (implicit contacts, docs/core-contact.md "Implicit
    contacts"): optionally the loads also depend on the segment's own rates
    of this step, linearly,
        F = force  - Rvv v - Rvw w,   T = torque - Rwv v - Rww w,
    (v the start-hinge velocity, w the angular velocity), an extra
    resistance the stepper adds to the hydrodynamic one in a backward-Euler
    solve. A contact of coefficient matrix C (symmetric, >= 0) acting on the
    velocity of its point at arm r, f = -C (v + w x r - u_ref), adds
        Rvv += C, Rvw -= C [r]x, Rwv += [r]x C, Rww -= [r]x C [r]x
    and the constant part C u_ref to force (r x C u_ref to torque). Empty
    response vectors: explicit loads only.

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_SegmentLoads_H
#define fiberCore_SegmentLoads_H

#include "geometry/Segment.H"
#include <vector>

namespace fiberCore
{

struct SegmentLoads
{
    //- Force on each segment [N]
    std::vector<Vector3> force;

    //- Moment of those forces about the segment's start hinge [N m]
    std::vector<Vector3> torque;

    //- Linearised response [N s/m, N s, N s, N m s] (empty: none)
    std::vector<Matrix3> Rvv, Rvw, Rwv, Rww;

    //- Size for n segments, all zero (and no response)
    void reset(std::size_t n)
    {
        force.assign(n, Vector3::Zero());
        torque.assign(n, Vector3::Zero());
        Rvv.clear();
        Rvw.clear();
        Rwv.clear();
        Rww.clear();
    }

    //- Size the response for n segments, all zero
    void resetResponse(std::size_t n)
    {
        Rvv.assign(n, Matrix3::Zero());
        Rvw.assign(n, Matrix3::Zero());
        Rwv.assign(n, Matrix3::Zero());
        Rww.assign(n, Matrix3::Zero());
    }

    //- The loads carry a linearised response
    bool hasResponse() const
    {
        return !Rvv.empty();
    }

    //- Add force f acting at arm r from the start hinge of segment k
    void add(std::size_t k, const Vector3& r, const Vector3& f)
    {
        force[k] += f;
        torque[k] += r.cross(f);
    }

    //- Add the response f = -C (v + w x r - uRef) at arm r of segment k
    //  (C symmetric; needs resetResponse)
    void addResponse
    (
        std::size_t k,
        const Vector3& r,
        const Matrix3& C,
        const Vector3& uRef
    )
    {
        Matrix3 S;
        S << 0, -r.z(), r.y(),
             r.z(), 0, -r.x(),
             -r.y(), r.x(), 0;
        // v + w x r = v - [r]x w
        Rvv[k] += C;
        Rvw[k] -= C*S;
        Rwv[k] += S*C;
        Rww[k] -= S*C*S;
        add(k, r, C*uRef);
    }
};

} // End namespace fiberCore

#endif
