/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::WallPlane

Description
    Contact of capsules with fixed walls (docs/model.md "Walls"):
    - A wall face is a plane through point with unit normal pointing into
      the fluid. The closest axis point x (closestPointToPlane) has signed
      height d = (x - point).normal; the gap ratio is h = max(d, 0)/a - 1
      (the cap touches at d = a), so the force stays finite, A_ev (e^{B_ev}
      - ...), even with the axis through the wall. Force F^ev(h) normal on
      the segment, acting at the foot of x on the plane.
    - A wall edge is a fixed Segment of radius 0: pairContact with the edge
      as B (gap ratio |G|/a - 1); the fiber segment receives -force.
    Friction as for fiber pairs with the wall at rest.
    Every segment is tested against every plane and edge (O(N n_walls)),
    with an axis-aligned box test before the edge narrow phase.

Usage
    std::vector<WallPlane> planes{{Vector3(0, 0, 0), Vector3(0, 1, 0)}};
    addWallLoads(segments, v, w, planes, edges, par, loads);

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_WallContact_H
#define fiberCore_WallContact_H

#include "contact/PairContact.H"

namespace fiberCore
{

struct WallPlane
{
    //- A point of the plane [m]
    Vector3 point;

    //- Unit normal, pointing into the fluid
    Vector3 normal;

    //- Velocity of the wall [m/s] (its motion in its own plane, e.g. a
    //  Couette wall; the friction law and the implicit response use it)
    Vector3 velocity = Vector3::Zero();
};


//- Contact of A with a wall plane; force is the force on A
PairContact wallPlaneContact
(
    const Segment& A,
    const Vector3& vA,
    const Vector3& wA,
    const WallPlane& wall,
    const ContactParameters& par
);

//- Add the wall-face and wall-edge contact forces on all segments to
//  loads; v, w as in addContactLoads (empty: no friction). Returns the
//  number of active contacts. Implicit (par.implicit, loads.resetResponse
//  called): the response dt kN n n + cT (I - n n) on the segment's
//  velocity at the contact point relative to the wall's (backward Euler,
//  the wall's motion is known: factor 1)
int addWallLoads
(
    const std::vector<Segment>& segments,
    const std::vector<Vector3>& v,
    const std::vector<Vector3>& w,
    const std::vector<WallPlane>& planes,
    const std::vector<Segment>& edges,
    const ContactParameters& par,
    SegmentLoads& loads
);

} // End namespace fiberCore

#endif
