/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::SegmentTriangle

Description
    Closest points of a capsule axis (Segment) and a triangle P0 P1 P2
    (docs/model.md "Walls"): the minimum of |q - x(s)| over s in
    [0, l] and q in the closed triangle, with the feature of the triangle
    that holds q (its interior, an edge k = P_k P_{k+1}, or a vertex k).

    The minimum over the product of two convex sets is either a crossing
    (the axis passes through the triangle: distance 0), or has q on the
    triangle's boundary, or has x at an end of the axis with q in the
    interior (x - q along the normal). A pair with both x and q interior
    needs the axis parallel to the plane, where an end gives the same
    distance. So the minimum of the three end-free candidates (crossing,
    axis against each edge by closestPoints, each end against the
    triangle) is exact.

    Ties (an axis parallel to the plane): the boundary wins against an end
    over the interior unless the end is closer by more than 1e-10 of the
    squared distance; with both ends over the interior at equal heights
    (1e-12 l) the middle of the axis is taken, as closestPointToPlane does.
    Each edge is computed from its lexicographically smaller end, so two
    triangles sharing an edge get bit-identical results for it. An edge
    point within 1e-9 of the edge length of an end is that vertex.
    Degenerate triangles (area below 1e-24 of the squared size) are their
    edges. No finite input gives NaN.

Usage
    SegmentTriangleClosest c = closestPointsSegmentTriangle(A, P0, P1, P2);
    double dist = c.G.norm();       // c.G = c.q - A.at(c.sA)
    if (c.feature == TriangleFeature::edge) { ... c.index ... }

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_SegmentTriangle_H
#define fiberCore_SegmentTriangle_H

#include "geometry/Segment.H"

namespace fiberCore
{

//- The part of a triangle that holds a closest point
enum class TriangleFeature
{
    face,       //- the open interior (or a crossing)
    edge,       //- edge index = P_index P_(index+1)
    vertex      //- vertex P_index
};


struct SegmentTriangleClosest
{
    //- Arc length of the closest axis point, in [0, l]
    double sA = 0.0;

    //- Closest point of the triangle [m]
    Vector3 q = Vector3::Zero();

    //- G = q - x(sA)
    Vector3 G = Vector3::Zero();

    //- The feature that holds q, and its local index (edge or vertex)
    TriangleFeature feature = TriangleFeature::face;
    int index = 0;
};


//- Closest point of the triangle P0 P1 P2 to x, with its feature
//  (Ericson, Real-Time Collision Detection, 5.1.5)
SegmentTriangleClosest closestPointOnTriangle
(
    const Vector3& x,
    const Vector3& P0,
    const Vector3& P1,
    const Vector3& P2
);

//- Closest points of the axis of A and the triangle P0 P1 P2
SegmentTriangleClosest closestPointsSegmentTriangle
(
    const Segment& A,
    const Vector3& P0,
    const Vector3& P1,
    const Vector3& P2
);

} // End namespace fiberCore

#endif
