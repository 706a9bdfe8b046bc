/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "geometry/SegmentTriangle.H"
#include "geometry/ClosestPoints.H"

#include <cfloat>
#include <cmath>
#include <limits>

namespace
{

using fiberCore::Vector3;
using fiberCore::TriangleFeature;

// An edge point this close (fraction of the edge length) to an end is the
// vertex: the feature then does not depend on which triangle computed it
constexpr double vertexSnap = 1e-9;

bool lexLess(const Vector3& a, const Vector3& b)
{
    if (a.x() != b.x()) return a.x() < b.x();
    if (a.y() != b.y()) return a.y() < b.y();
    return a.z() < b.z();
}

// The closest point of the triangle's boundary (its three edges as
// zero-radius segments) to the axis of A, if nearer than best2
void boundaryCandidate
(
    const fiberCore::Segment& A,
    const Vector3 P[3],
    fiberCore::SegmentTriangleClosest& best,
    double& best2
)
{
    for (int k = 0; k < 3; ++k)
    {
        // From the lexicographically smaller end: bit-identical in both
        // triangles that share the edge
        int i0 = k;
        int i1 = (k + 1)%3;
        if (lexLess(P[i1], P[i0]))
        {
            std::swap(i0, i1);
        }
        const Vector3 d = P[i1] - P[i0];
        const double len = d.norm();
        const fiberCore::Segment E
        {
            P[i0], len > 0.0 ? Vector3(d/len) : Vector3(1, 0, 0), len, 0.0
        };
        const fiberCore::ClosestPoints cp = fiberCore::closestPoints(A, E);
        const double d2 = cp.G.squaredNorm();
        if (d2 < best2)
        {
            best2 = d2;
            best.sA = cp.sA;
            best.G = cp.G;
            best.q = A.at(cp.sA) + cp.G;
            if (cp.sB <= vertexSnap*len)
            {
                best.feature = TriangleFeature::vertex;
                best.index = i0;
                best.q = P[i0];
                best.G = best.q - A.at(cp.sA);
            }
            else if (cp.sB >= (1.0 - vertexSnap)*len)
            {
                best.feature = TriangleFeature::vertex;
                best.index = i1;
                best.q = P[i1];
                best.G = best.q - A.at(cp.sA);
            }
            else
            {
                best.feature = TriangleFeature::edge;
                best.index = k;
            }
        }
    }
}

} // End anonymous namespace


fiberCore::SegmentTriangleClosest fiberCore::closestPointOnTriangle
(
    const Vector3& p,
    const Vector3& a,
    const Vector3& b,
    const Vector3& c
)
{
    SegmentTriangleClosest r;
    const Vector3 ab = b - a;
    const Vector3 ac = c - a;
    const Vector3 ap = p - a;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0)
    {
        r.q = a;
        r.feature = TriangleFeature::vertex;
        r.index = 0;
        r.G = r.q - p;
        return r;
    }
    const Vector3 bp = p - b;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3)
    {
        r.q = b;
        r.feature = TriangleFeature::vertex;
        r.index = 1;
        r.G = r.q - p;
        return r;
    }
    const double vc = d1*d4 - d3*d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0)
    {
        r.q = a + (d1/(d1 - d3))*ab;
        r.feature = TriangleFeature::edge;
        r.index = 0;
        r.G = r.q - p;
        return r;
    }
    const Vector3 cp = p - c;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6)
    {
        r.q = c;
        r.feature = TriangleFeature::vertex;
        r.index = 2;
        r.G = r.q - p;
        return r;
    }
    const double vb = d5*d2 - d1*d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0)
    {
        r.q = a + (d2/(d2 - d6))*ac;
        r.feature = TriangleFeature::edge;
        r.index = 2;
        r.G = r.q - p;
        return r;
    }
    const double va = d3*d6 - d5*d4;
    const double e43 = d4 - d3;
    const double e56 = d5 - d6;
    if (va <= 0.0 && e43 >= 0.0 && e56 >= 0.0 && e43 + e56 > 0.0)
    {
        r.q = b + (e43/(e43 + e56))*(c - b);
        r.feature = TriangleFeature::edge;
        r.index = 1;
        r.G = r.q - p;
        return r;
    }
    const double sum = va + vb + vc;
    if (!(sum > 0.0))
    {
        // Degenerate triangle: the nearest of its edges as zero-radius
        // segments of a point
        const Vector3 P[3] = {a, b, c};
        const Segment X{p, Vector3(1, 0, 0), 0.0, 0.0};
        double best2 = std::numeric_limits<double>::infinity();
        boundaryCandidate(X, P, r, best2);
        return r;
    }
    r.q = a + (vb/sum)*ab + (vc/sum)*ac;
    r.feature = TriangleFeature::face;
    r.index = 0;
    r.G = r.q - p;
    return r;
}


fiberCore::SegmentTriangleClosest fiberCore::closestPointsSegmentTriangle
(
    const Segment& A,
    const Vector3& P0,
    const Vector3& P1,
    const Vector3& P2
)
{
    const Vector3 P[3] = {P0, P1, P2};
    const Vector3 n = (P1 - P0).cross(P2 - P0);
    const double n2 = n.squaredNorm();
    const double size2 = std::max
    (
        {(P1 - P0).squaredNorm(), (P2 - P1).squaredNorm(), (P0 - P2).squaredNorm()}
    );
    const bool degenerate = !(n2 > 1e-24*size2*size2 + DBL_MIN);

    if (!degenerate)
    {
        // Crossing: the axis passes through the closed triangle
        const Vector3 nh = n/std::sqrt(n2);
        const double h0 = (A.x0 - P0).dot(nh);
        const double h1 = (A.end() - P0).dot(nh);
        if (h0 != h1 && ((h0 <= 0.0 && h1 >= 0.0) || (h0 >= 0.0 && h1 <= 0.0)))
        {
            const double s = A.l*h0/(h0 - h1);
            const Vector3 c = A.at(s);
            const Vector3 q = c - ((c - P0).dot(nh))*nh;
            const double u = (P1 - q).cross(P2 - q).dot(n);
            const double v = (P2 - q).cross(P0 - q).dot(n);
            const double w = (P0 - q).cross(P1 - q).dot(n);
            if (u >= 0.0 && v >= 0.0 && w >= 0.0)
            {
                SegmentTriangleClosest r;
                r.sA = s;
                r.q = q;
                r.G = q - c;
                r.feature = TriangleFeature::face;
                return r;
            }
        }
    }

    SegmentTriangleClosest best;
    double best2 = std::numeric_limits<double>::infinity();
    boundaryCandidate(A, P, best, best2);
    if (degenerate)
    {
        return best;
    }

    // An end (or, parallel to the plane, the middle) over the interior
    const Vector3 nh = n/std::sqrt(n2);
    const double h0 = (A.x0 - P0).dot(nh);
    const double h1 = (A.end() - P0).dot(nh);
    const bool parallel = std::abs(h1 - h0) <= 1e-12*A.l;
    const double sTry[3] = {0.5*A.l, 0.0, A.l};
    for (int i = parallel ? 0 : 1; i < 3; ++i)
    {
        const Vector3 x = A.at(sTry[i]);
        const SegmentTriangleClosest r = closestPointOnTriangle(x, P0, P1, P2);
        const double d2 = r.G.squaredNorm();
        if (r.feature == TriangleFeature::face && d2 < best2*(1.0 - 1e-10))
        {
            best = r;
            best.sA = sTry[i];
            best2 = d2;
        }
        if (parallel && i == 0 && r.feature == TriangleFeature::face)
        {
            break;
        }
    }
    return best;
}
