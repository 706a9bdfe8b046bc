/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Unit tests of closestPoints (MODEL.md "Contacts"): analytic cases
    (parallel, crossing, skew, end-to-end, T-shaped cap-cylinder,
    degenerate) and random pairs against an independent brute-force
    reference.

    Reference: d(s) = distance from A(s) to segment B (exact point-segment
    projection, clamped) is convex in s (distance to a convex set composed
    with an affine map), so a golden-section search over s in [0, lA] finds
    its minimum; a dense sample of 401 points checks the search. d is
    1-Lipschitz in s (|pA| = 1), so stopping at bracket width w = 1e-11 lA
    gives the reference distance to within w. The tested code is exact up to
    round-off (~1e-15 of the coordinates, times the conditioning of
    near-parallel pairs, where the distance is stationary so the error stays
    second order). Tolerance: 1e-9 of the problem size.

\*---------------------------------------------------------------------------*/

#include "geometry/ClosestPoints.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fiberCore;

namespace
{

// Exact distance from point x to segment B
double pointSegmentDistance(const Vector3& x, const Segment& B)
{
    double t = (B.l > 0.0) ? (x - B.x0).dot(B.p) : 0.0;
    t = std::min(std::max(t, 0.0), B.l);
    return (B.at(t) - x).norm();
}

// Brute-force reference distance between the axes of A and B
double referenceDistance(const Segment& A, const Segment& B)
{
    auto d = [&](double s) { return pointSegmentDistance(A.at(s), B); };
    if (A.l <= 0.0)
    {
        return d(0.0);
    }
    const double phi = 0.5*(std::sqrt(5.0) - 1.0);
    double lo = 0.0;
    double hi = A.l;
    double x1 = hi - phi*(hi - lo);
    double x2 = lo + phi*(hi - lo);
    double f1 = d(x1);
    double f2 = d(x2);
    while (hi - lo > 1e-11*A.l)
    {
        if (f1 < f2)
        {
            hi = x2; x2 = x1; f2 = f1;
            x1 = hi - phi*(hi - lo); f1 = d(x1);
        }
        else
        {
            lo = x1; x1 = x2; f1 = f2;
            x2 = lo + phi*(hi - lo); f2 = d(x2);
        }
    }
    double best = std::min({d(0.0), d(A.l), d(0.5*(lo + hi))});
    // Dense sample: no sample may beat the search (checks convexity use)
    for (int k = 0; k <= 400; ++k)
    {
        const double ds = d(A.l*k/400.0);
        EXPECT_GE(ds, best - 1e-11*A.l);
    }
    return best;
}

Segment makeSegment(const Vector3& x0, const Vector3& dir, double l)
{
    return Segment{x0, dir.normalized(), l, 0.1};
}

// Checks common to every result: parameters in range, G consistent
void checkConsistent(const Segment& A, const Segment& B, const ClosestPoints& c)
{
    ASSERT_TRUE(std::isfinite(c.sA) && std::isfinite(c.sB) && c.G.allFinite());
    EXPECT_GE(c.sA, 0.0);
    EXPECT_LE(c.sA, A.l);
    EXPECT_GE(c.sB, 0.0);
    EXPECT_LE(c.sB, B.l);
    const double scale = 1.0 + A.x0.norm() + B.x0.norm() + A.l + B.l;
    EXPECT_NEAR((c.G - (B.at(c.sB) - A.at(c.sA))).norm(), 0.0, 1e-14*scale);
}

} // End anonymous namespace


// Round-off tolerance for the analytic cases: unit-size inputs, a few
// operations of eps_mach = 2.2e-16 each
constexpr double tolExact = 1e-13;

TEST(closestPoints, parallelOffset)
{
    // Two parallel unit axes 0.3 apart, B shifted by 0.4 along x: the
    // overlap of the projections is [0.4, 1], so sA = 0.7 (middle), sB = 0.3
    const Segment A = makeSegment(Vector3(0, 0, 0), Vector3(1, 0, 0), 1.0);
    const Segment B = makeSegment(Vector3(0.4, 0.3, 0), Vector3(1, 0, 0), 1.0);
    const ClosestPoints c = closestPoints(A, B);
    checkConsistent(A, B, c);
    EXPECT_NEAR(c.G.norm(), 0.3, tolExact);
    EXPECT_NEAR(c.sA, 0.7, tolExact);
    EXPECT_NEAR(c.sB, 0.3, tolExact);
    EXPECT_NEAR(c.G.dot(Vector3(1, 0, 0)), 0.0, tolExact);
}

TEST(closestPoints, antiParallelOffset)
{
    // B runs back from x = 1.4 to 0.4; overlap [0.4, 1], middle 0.7
    const Segment A = makeSegment(Vector3(0, 0, 0), Vector3(1, 0, 0), 1.0);
    const Segment B = makeSegment(Vector3(1.4, 0, 0.2), Vector3(-1, 0, 0), 1.0);
    const ClosestPoints c = closestPoints(A, B);
    checkConsistent(A, B, c);
    EXPECT_NEAR(c.G.norm(), 0.2, tolExact);
    EXPECT_NEAR(c.sA, 0.7, tolExact);
    EXPECT_NEAR(c.sB, 0.7, tolExact);
}

TEST(closestPoints, collinearOverlapping)
{
    const Segment A = makeSegment(Vector3(0, 0, 0), Vector3(0, 0, 1), 2.0);
    const Segment B = makeSegment(Vector3(0, 0, 1), Vector3(0, 0, 1), 2.0);
    const ClosestPoints c = closestPoints(A, B);
    checkConsistent(A, B, c);
    EXPECT_NEAR(c.G.norm(), 0.0, tolExact);
    EXPECT_NEAR(c.sA, 1.5, tolExact);
    EXPECT_NEAR(c.sB, 0.5, tolExact);
}

TEST(closestPoints, parallelDisjointEnds)
{
    // Parallel, no overlap of projections: A's end to B's start
    const Segment A = makeSegment(Vector3(0, 0, 0), Vector3(1, 0, 0), 1.0);
    const Segment B = makeSegment(Vector3(1.5, 0.2, 0), Vector3(1, 0, 0), 1.0);
    const ClosestPoints c = closestPoints(A, B);
    checkConsistent(A, B, c);
    EXPECT_NEAR(c.sA, 1.0, tolExact);
    EXPECT_NEAR(c.sB, 0.0, tolExact);
    EXPECT_NEAR(c.G.norm(), std::hypot(0.5, 0.2), tolExact);
}

TEST(closestPoints, crossing)
{
    // Axes cross at (0.5, 0.5, 0)
    const Segment A = makeSegment(Vector3(0, 0, 0), Vector3(1, 1, 0), std::sqrt(2.0));
    const Segment B = makeSegment(Vector3(1, 0, 0), Vector3(-1, 1, 0), std::sqrt(2.0));
    const ClosestPoints c = closestPoints(A, B);
    checkConsistent(A, B, c);
    EXPECT_NEAR(c.G.norm(), 0.0, tolExact);
    EXPECT_NEAR(c.sA, std::sqrt(0.5), tolExact);
    EXPECT_NEAR(c.sB, std::sqrt(0.5), tolExact);
}

TEST(closestPoints, skewPerpendicular)
{
    // A along x through the origin, B along y at x = 0.3, z = 0.25:
    // interior closest points, G = (0, 0, 0.25)
    const Segment A = makeSegment(Vector3(-1, 0, 0), Vector3(1, 0, 0), 2.0);
    const Segment B = makeSegment(Vector3(0.3, -0.5, 0.25), Vector3(0, 1, 0), 1.0);
    const ClosestPoints c = closestPoints(A, B);
    checkConsistent(A, B, c);
    EXPECT_NEAR((c.G - Vector3(0, 0, 0.25)).norm(), 0.0, tolExact);
    EXPECT_NEAR(c.sA, 1.3, tolExact);
    EXPECT_NEAR(c.sB, 0.5, tolExact);
}

TEST(closestPoints, endToEnd)
{
    // Collinear, end of A 0.2 before the start of B: cap-cap
    const Segment A = makeSegment(Vector3(0, 0, 0), Vector3(0, 1, 0), 1.0);
    const Segment B = makeSegment(Vector3(0, 1.2, 0), Vector3(0, 1, 0), 1.0);
    const ClosestPoints c = closestPoints(A, B);
    checkConsistent(A, B, c);
    EXPECT_NEAR(c.sA, 1.0, tolExact);
    EXPECT_NEAR(c.sB, 0.0, tolExact);
    EXPECT_NEAR((c.G - Vector3(0, 0.2, 0)).norm(), 0.0, tolExact);

    // Oblique cap-cap: C starts at (0.2, 1.3, 0.1), beyond A's end
    // (0, 1, 0), and runs away from it along (1, 1, 1): the squared
    // distance (0.2 + u)^2 + (0.3 + u)^2 + (0.1 + u)^2 grows with u >= 0
    const Segment C = makeSegment(Vector3(0.2, 1.3, 0.1), Vector3(1, 1, 1), 1.0);
    const ClosestPoints d = closestPoints(A, C);
    checkConsistent(A, C, d);
    EXPECT_NEAR(d.sA, 1.0, tolExact);
    EXPECT_NEAR(d.sB, 0.0, tolExact);
    EXPECT_NEAR(d.G.norm(), std::sqrt(0.14), tolExact);
}

TEST(closestPoints, tShapedCapCylinder)
{
    // B's start cap 0.3 above the middle of A's cylinder, B pointing away
    const Segment A = makeSegment(Vector3(0, 0, 0), Vector3(1, 0, 0), 1.0);
    const Segment B = makeSegment(Vector3(0.4, 0.3, 0), Vector3(0, 1, 0), 1.0);
    const ClosestPoints c = closestPoints(A, B);
    checkConsistent(A, B, c);
    EXPECT_NEAR(c.sA, 0.4, tolExact);
    EXPECT_NEAR(c.sB, 0.0, tolExact);
    EXPECT_NEAR((c.G - Vector3(0, 0.3, 0)).norm(), 0.0, tolExact);
    // Swapped roles give the mirrored answer
    const ClosestPoints s = closestPoints(B, A);
    EXPECT_NEAR(s.sA, 0.0, tolExact);
    EXPECT_NEAR(s.sB, 0.4, tolExact);
    EXPECT_NEAR((s.G + c.G).norm(), 0.0, tolExact);
}

TEST(closestPoints, degenerate)
{
    const Segment A = makeSegment(Vector3(0, 0, 0), Vector3(1, 0, 0), 1.0);

    // Zero-length B (a sphere) beside A
    const Segment P = Segment{Vector3(0.25, 0.5, 0), Vector3(1, 0, 0), 0.0, 0.1};
    ClosestPoints c = closestPoints(A, P);
    checkConsistent(A, P, c);
    EXPECT_NEAR(c.sA, 0.25, tolExact);
    EXPECT_NEAR(c.G.norm(), 0.5, tolExact);

    // Both zero length, and coincident
    const Segment Q = Segment{Vector3(1, 2, 3), Vector3(0, 0, 1), 0.0, 0.1};
    c = closestPoints(P, Q);
    checkConsistent(P, Q, c);
    EXPECT_NEAR(c.G.norm(), (Q.x0 - P.x0).norm(), tolExact);
    c = closestPoints(Q, Q);
    checkConsistent(Q, Q, c);
    EXPECT_EQ(c.G.norm(), 0.0);

    // Identical segments, and a zero direction vector (treated as a point)
    c = closestPoints(A, A);
    checkConsistent(A, A, c);
    EXPECT_NEAR(c.G.norm(), 0.0, tolExact);
    const Segment Z = Segment{Vector3(0.5, 0.1, 0), Vector3::Zero(), 1.0, 0.1};
    c = closestPoints(A, Z);
    checkConsistent(A, Z, c);
    EXPECT_NEAR(c.G.norm(), 0.1, tolExact);

    // Nearly parallel (angle 1e-9): either branch, distance exact
    const Segment N = makeSegment(Vector3(0.2, 0.1, 0), Vector3(1, 1e-9, 0), 1.0);
    c = closestPoints(A, N);
    checkConsistent(A, N, c);
    EXPECT_NEAR(c.G.norm(), referenceDistance(A, N), 1e-9);
}

TEST(closestPoints, randomPairsAgainstBruteForce)
{
    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::uniform_real_distribution<double> L(0.0, 2.0);
    auto randomDir = [&]()
    {
        Vector3 d;
        do { d = Vector3(U(gen), U(gen), U(gen)); } while (d.norm() < 0.1);
        return Vector3(d.normalized());
    };

    int nCases = 0;
    for (int k = 0; k < 3000; ++k)
    {
        Segment A = makeSegment(Vector3(U(gen), U(gen), U(gen)), randomDir(), L(gen));
        Segment B = makeSegment(Vector3(U(gen), U(gen), U(gen)), randomDir(), L(gen));
        // Every 4th pair: B (anti)parallel to A; every 7th: zero length;
        // every 11th: B collinear with A (shifted along the axis)
        if (k % 4 == 1)
        {
            B.p = (k % 8 == 1) ? A.p : Vector3(-A.p);
        }
        if (k % 7 == 3)
        {
            B.l = 0.0;
        }
        if (k % 11 == 5)
        {
            B.p = A.p;
            B.x0 = A.x0 + U(gen)*A.p;
        }

        const ClosestPoints c = closestPoints(A, B);
        checkConsistent(A, B, c);
        const double ref = referenceDistance(A, B);
        // 1e-9 of the unit problem size (see the file header)
        EXPECT_NEAR(c.G.norm(), ref, 1e-9) << "pair " << k;

        // Symmetry: swapping A and B gives the same distance
        const ClosestPoints s = closestPoints(B, A);
        EXPECT_NEAR(s.G.norm(), c.G.norm(), 1e-12);
        ++nCases;
    }
    EXPECT_EQ(nCases, 3000);
}

TEST(closestPoints, plane)
{
    const Vector3 P(0, 0, 0);
    const Vector3 n(0, 0, 1);
    // Tilted: lower end first
    const Segment A = makeSegment(Vector3(0, 0, 0.5), Vector3(1, 0, 1), 1.0);
    ClosestPoints c = closestPointToPlane(A, P, n);
    EXPECT_NEAR(c.sA, 0.0, tolExact);
    EXPECT_NEAR((c.G - Vector3(0, 0, -0.5)).norm(), 0.0, tolExact);
    // Pointing down: the end
    const Segment B = makeSegment(Vector3(0, 0, 2.0), Vector3(0, 0, -1), 1.0);
    c = closestPointToPlane(B, P, n);
    EXPECT_NEAR(c.sA, 1.0, tolExact);
    EXPECT_NEAR(c.G.norm(), 1.0, tolExact);
    // Parallel: the middle
    const Segment C = makeSegment(Vector3(0, 0, 0.3), Vector3(0, 1, 0), 1.0);
    c = closestPointToPlane(C, P, n);
    EXPECT_NEAR(c.sA, 0.5, tolExact);
    EXPECT_NEAR(c.G.norm(), 0.3, tolExact);
}
