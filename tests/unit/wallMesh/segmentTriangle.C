/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Unit tests of the capsule-axis/triangle closest points
    (geometry/SegmentTriangle): against an independent brute force over
    random segments and triangles, and the parallel, crossing, edge, vertex
    and degenerate cases with known answers.

\*---------------------------------------------------------------------------*/

#include "geometry/SegmentTriangle.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fiberCore;

namespace
{

// Independent reference: distance of a point to a triangle as the smaller
// of the distance to the plane (foot inside, by the signs of the three
// sub-triangle areas) and the distances to the three edges
double pointSegmentDistance(const Vector3& x, const Vector3& a, const Vector3& b)
{
    const Vector3 d = b - a;
    const double dd = d.squaredNorm();
    const double t = dd > 0.0 ? std::clamp((x - a).dot(d)/dd, 0.0, 1.0) : 0.0;
    return (a + t*d - x).norm();
}

double pointTriangleDistance
(
    const Vector3& x,
    const Vector3& P0,
    const Vector3& P1,
    const Vector3& P2
)
{
    double best = std::min
    (
        {pointSegmentDistance(x, P0, P1), pointSegmentDistance(x, P1, P2),
         pointSegmentDistance(x, P2, P0)}
    );
    const Vector3 n = (P1 - P0).cross(P2 - P0);
    if (n.squaredNorm() > 0.0)
    {
        const Vector3 nh = n.normalized();
        const Vector3 f = x - (x - P0).dot(nh)*nh;
        const bool in =
            (P1 - P0).cross(f - P0).dot(n) >= 0.0
         && (P2 - P1).cross(f - P1).dot(n) >= 0.0
         && (P0 - P2).cross(f - P2).dot(n) >= 0.0;
        if (in)
        {
            best = std::min(best, std::abs((x - P0).dot(nh)));
        }
    }
    return best;
}

// The distance to the triangle along the axis is convex in s (distance to
// a convex set along a line): a ternary search finds its minimum. After
// 200 steps the bracket is (2/3)^200 l ~ 1e-35 l; the distance is then
// exact to rounding (~1e-15 of the size)
double bruteForce
(
    const Segment& A,
    const Vector3& P0,
    const Vector3& P1,
    const Vector3& P2
)
{
    double lo = 0.0;
    double hi = A.l;
    for (int it = 0; it < 200; ++it)
    {
        const double m1 = lo + (hi - lo)/3.0;
        const double m2 = hi - (hi - lo)/3.0;
        if (pointTriangleDistance(A.at(m1), P0, P1, P2) < pointTriangleDistance(A.at(m2), P0, P1, P2))
        {
            hi = m2;
        }
        else
        {
            lo = m1;
        }
    }
    return std::min
    (
        {pointTriangleDistance(A.at(0.5*(lo + hi)), P0, P1, P2),
         pointTriangleDistance(A.x0, P0, P1, P2),
         pointTriangleDistance(A.end(), P0, P1, P2)}
    );
}

const Vector3 P0(0, 0, 0);
const Vector3 P1(2, 0, 0);
const Vector3 P2(0, 2, 0);

Segment seg(const Vector3& a, const Vector3& b)
{
    return Segment{a, (b - a).normalized(), (b - a).norm(), 0.1};
}

} // End anonymous namespace


TEST(segmentTriangle, randomAgainstBruteForce)
{
    // Distances agree to rounding (1e-12 of the unit size: the reference
    // is exact to ~1e-15, the kernel's closestPoints to ~1e-14 in the
    // near-parallel branch); the returned pair is consistent: x on the
    // axis, q on the triangle, |G| the distance
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-1.5, 1.5);
    int nParallel = 0;
    for (int trial = 0; trial < 20000; ++trial)
    {
        const Vector3 Q0(U(rng), U(rng), U(rng));
        const Vector3 Q1(U(rng), U(rng), U(rng));
        const Vector3 Q2(U(rng), U(rng), U(rng));
        Vector3 a(U(rng), U(rng), U(rng));
        Vector3 b(U(rng), U(rng), U(rng));
        if (trial%4 == 0)
        {
            // Parallel to the triangle's plane
            const Vector3 n = (Q1 - Q0).cross(Q2 - Q0).normalized();
            b -= (b - a).dot(n)*n;
            ++nParallel;
        }
        const Segment A = seg(a, b);
        const SegmentTriangleClosest c = closestPointsSegmentTriangle(A, Q0, Q1, Q2);
        const double ref = bruteForce(A, Q0, Q1, Q2);
        ASSERT_NEAR(c.G.norm(), ref, 1e-12) << "trial " << trial;
        ASSERT_GE(c.sA, 0.0);
        ASSERT_LE(c.sA, A.l);
        ASSERT_NEAR((c.q - A.at(c.sA) - c.G).norm(), 0.0, 1e-14);
        ASSERT_NEAR(pointTriangleDistance(c.q, Q0, Q1, Q2), 0.0, 1e-12);
    }
    EXPECT_EQ(nParallel, 5000);
}


TEST(segmentTriangle, parallelOverInteriorTakesTheMiddle)
{
    const Segment A = seg(Vector3(0.2, 0.3, 0.5), Vector3(0.8, 0.3, 0.5));
    const SegmentTriangleClosest c = closestPointsSegmentTriangle(A, P0, P1, P2);
    EXPECT_EQ(c.feature, TriangleFeature::face);
    EXPECT_NEAR(c.sA, 0.5*A.l, 1e-15);
    EXPECT_NEAR((c.q - Vector3(0.5, 0.3, 0)).norm(), 0.0, 1e-15);
}


TEST(segmentTriangle, tiltedEndOverInterior)
{
    // The lower end (0.5, 0.5, 0.2) is over the interior
    const Segment A = seg(Vector3(0.5, 0.5, 0.2), Vector3(0.6, 0.4, 1.0));
    const SegmentTriangleClosest c = closestPointsSegmentTriangle(A, P0, P1, P2);
    EXPECT_EQ(c.feature, TriangleFeature::face);
    EXPECT_DOUBLE_EQ(c.sA, 0.0);
    EXPECT_NEAR(c.G.norm(), 0.2, 1e-15);
}


TEST(segmentTriangle, crossing)
{
    const Segment A = seg(Vector3(0.5, 0.5, -0.3), Vector3(0.5, 0.5, 0.7));
    const SegmentTriangleClosest c = closestPointsSegmentTriangle(A, P0, P1, P2);
    EXPECT_EQ(c.feature, TriangleFeature::face);
    EXPECT_NEAR(c.sA, 0.3, 1e-15);
    EXPECT_NEAR(c.G.norm(), 0.0, 1e-15);
}


TEST(segmentTriangle, edgeAndVertex)
{
    // Beyond the hypotenuse P1 P2 (local edge 1), crossing over it in y = x
    const Segment E = seg(Vector3(1.5, 1.5, 0.3), Vector3(1.5, 1.5, 1.0));
    const SegmentTriangleClosest ce = closestPointsSegmentTriangle(E, P0, P1, P2);
    EXPECT_EQ(ce.feature, TriangleFeature::edge);
    EXPECT_EQ(ce.index, 1);
    EXPECT_NEAR((ce.q - Vector3(1, 1, 0)).norm(), 0.0, 1e-14);
    EXPECT_NEAR(ce.G.norm(), std::sqrt(0.5 + 0.09), 1e-14);

    // Beyond the corner P1 = (2, 0, 0)
    const Segment V = seg(Vector3(2.5, -0.4, 0.1), Vector3(3.0, -0.9, 0.1));
    const SegmentTriangleClosest cv = closestPointsSegmentTriangle(V, P0, P1, P2);
    EXPECT_EQ(cv.feature, TriangleFeature::vertex);
    EXPECT_EQ(cv.index, 1);
    EXPECT_EQ(cv.q, P1);
    EXPECT_NEAR(cv.G.norm(), std::sqrt(0.25 + 0.16 + 0.01), 1e-14);

    // Parallel to the plane and across the edge P0 P2 (x = 0): the interior
    // and the edge are equally near; the boundary wins the tie
    const Segment T = seg(Vector3(-0.5, 0.5, 0.2), Vector3(0.3, 0.5, 0.2));
    const SegmentTriangleClosest ct = closestPointsSegmentTriangle(T, P0, P1, P2);
    EXPECT_EQ(ct.feature, TriangleFeature::edge);
    EXPECT_EQ(ct.index, 2);
    EXPECT_NEAR(ct.G.norm(), 0.2, 1e-15);
}


TEST(segmentTriangle, sharedEdgeIsBitIdentical)
{
    // The same edge seen from the two triangles that share it
    // (a convex edge: the second triangle bends down, the axis is outside
    // both)
    const Vector3 Q(1.5, 1.5, -1.0);
    const Segment A = seg(Vector3(1.2, 1.2, 0.5), Vector3(1.5, 1.5, 1.2));
    const SegmentTriangleClosest c1 = closestPointsSegmentTriangle(A, P0, P1, P2);
    const SegmentTriangleClosest c2 = closestPointsSegmentTriangle(A, P2, P1, Q);
    ASSERT_EQ(c1.feature, TriangleFeature::edge);
    ASSERT_EQ(c2.feature, TriangleFeature::edge)
        << "q " << c2.q.transpose() << ", sA " << c2.sA << ", index " << c2.index;
    EXPECT_EQ(c1.q, c2.q);
    EXPECT_EQ(c1.sA, c2.sA);
}


TEST(segmentTriangle, degenerateTriangleIsItsEdges)
{
    const Segment A = seg(Vector3(1, 1, 1), Vector3(1, 1, 2));
    const SegmentTriangleClosest c =
        closestPointsSegmentTriangle(A, P0, P1, Vector3(1, 0, 0));
    EXPECT_TRUE(std::isfinite(c.G.norm()));
    EXPECT_NEAR(c.G.norm(), std::sqrt(2.0), 1e-14);
    EXPECT_NE(c.feature, TriangleFeature::face);
}
