/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::ClosestPoints

Description
    Closest points of the axes of two capsules (docs/model.md "Contacts"):
    the segment-segment distance with both arc-length parameters clamped to
    [0, l]. This covers cap-cap, cap-cylinder and cylinder-cylinder contact.
    For (near-)parallel axes the points are not unique: the code then picks
    the middle of the overlap of the two axes' projections, so that a
    contact force acts symmetrically. Zero-length segments are points.
    No input with finite coordinates gives NaN.

    Also the closest point of a segment axis to a plane (walls): the end
    nearer the plane, or the middle when the axis is parallel to it.

Usage
    ClosestPoints c = closestPoints(A, B);
    double dist = c.G.norm();      // axis-axis distance
    Vector3 xA = A.at(c.sA), xB = B.at(c.sB);   // xB - xA == c.G

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_ClosestPoints_H
#define fiberCore_ClosestPoints_H

#include "geometry/Segment.H"

namespace fiberCore
{

struct ClosestPoints
{
    //- Arc length of the closest point on A, in [0, A.l]
    double sA;

    //- Arc length of the closest point on B, in [0, B.l]
    double sB;

    //- G = xB(sB) - xA(sA)
    Vector3 G;
};

//- Closest points of the axes of A and B (parameters clamped to [0, l])
ClosestPoints closestPoints(const Segment& A, const Segment& B);

//- Closest point of the axis of A to the plane through P with unit normal
//  nw: returns sA and G = (foot of xA(sA) on the plane) - xA(sA); the signed
//  distance of xA(sA) from the plane is (xA(sA) - P).nw
ClosestPoints closestPointToPlane
(
    const Segment& A,
    const Vector3& P,
    const Vector3& nw
);

} // End namespace fiberCore

#endif
