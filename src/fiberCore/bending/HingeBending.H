/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::HingeBending

Description
    Linear hinge springs (docs/model.md "Bending"): the moment segment i-1
    exerts on segment i through hinge i is
        M_i = (E I/l_h) (theta/sin theta) (p_i x p_{i-1}),
        l_h = (l_{i-1} + l_i)/2,  I = pi d^4/64,
    |M_i| = E I theta/l_h; theta/sin theta is evaluated from
    theta = atan2(|p_i x p_{i-1}|, p_i.p_{i-1}) with a series below 1e-4
    (no 0/0 at theta = 0).

    Implicit form: the chain solve uses M_i at the new orientations,
    linearised in the angular velocities, p(t+dt) = p + dt w x p:
        M_i(t+dt) = M_i + c_i (Ja_i w_i + Jb_i w_{i-1}),
        c_i = dt (E I/l_h) (theta/sin theta),
        Ja_i = -Pi_i,  Jb_i = Pi_i,  Pi_i = I - m m^T,
        m = (p_{i-1} + p_i)/|p_{i-1} + p_i|.
    This is the exact Jacobian of the straight hinge (d(p_i x p_{i-1}) =
    -(I - p p^T)(w_i - w_{i-1}) dt at theta = 0) made symmetric for a bent
    one: the exact Jacobian of a bent hinge, p_i p_{i-1}^T - cos(theta) I,
    is not symmetric, and with the large c of stiff fibers its O(theta)
    antisymmetric part drives the weakly resisted spin of the segments
    unstable (seen for slenderBody out-of-plane orbits). The symmetric form
    only dissipates (c (w_i - w_{i-1})^T Pi (w_i - w_{i-1}) >= 0); it
    differs from the exact Jacobian at O(theta), which changes the
    linearisation error, not the consistency (the explicit M_i is exact).
    A rigid rotation of both segments gives no moment.

    The stable explicit time step is computed by bendingStableDt (linear
    analysis of the chain system, see docs/core-chain.md).

Usage
    bending { model linearHinge; linearHingeCoeffs { implicit true; } }

    \table
        Property | Description                    | Required | Default
        implicit | linearise M into the solve     | no       | true
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_HingeBending_H
#define fiberCore_HingeBending_H

#include "geometry/Segment.H"

namespace fiberCore
{

//- theta/sin(theta) for the hinge between directions pPrev and p, and theta
double thetaOverSin(const Vector3& pPrev, const Vector3& p, double* theta);

//- Moment on segment i (direction p) from segment i-1 (pPrev)
//  through a hinge of spring constant EI/lh
Vector3 hingeMoment
(
    const Vector3& pPrev,
    const Vector3& p,
    double EI,
    double lh
);

//- Pi = I - m m^T, m the unit mean direction of the hinge (implicit form)
Matrix3 bendingProjector(const Vector3& pPrev, const Vector3& p);

class HingeLaw;

//- Bending settings handed to the chain solve
struct HingeBending
{
    //- Bending on (false: no hinge moments)
    bool active = true;

    //- Linearise the moments into the chain system
    bool implicit = true;

    //- The hinge spring (not owned); null: LinearHinge
    const HingeLaw* law = nullptr;
};

} // End namespace fiberCore

#endif
