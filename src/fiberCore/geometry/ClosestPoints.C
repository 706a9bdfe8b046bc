/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "geometry/ClosestPoints.H"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace
{

double clamp01(double x)
{
    // Written so that NaN (0/0 cannot reach here, but be safe) maps to 0
    return (x > 0.0) ? ((x < 1.0) ? x : 1.0) : 0.0;
}

// sin^2 of the angle between the axes below which they count as parallel.
// Above it the line-line formula loses at most ~eps_mach/1e-12 = 1e-4 of the
// parameter along the flat direction, which changes the distance only to
// second order (the distance is stationary along that direction).
constexpr double parallelSin2 = 1e-12;

} // End anonymous namespace


fiberCore::ClosestPoints fiberCore::closestPoints
(
    const Segment& A,
    const Segment& B
)
{
    // Work with fractions s, t in [0, 1] of d1 = lA pA and d2 = lB pB, so
    // that zero-length segments are the a == 0 or e == 0 cases
    // (Ericson, Real-Time Collision Detection, 5.1.9)
    const Vector3 d1 = A.l*A.p;
    const Vector3 d2 = B.l*B.p;
    const Vector3 r = A.x0 - B.x0;
    const double a = d1.squaredNorm();
    const double e = d2.squaredNorm();
    const double f = d2.dot(r);

    // A length below 1e-12 of the problem size is a point
    const double tiny = 1e-24*(a + e + r.squaredNorm()) + DBL_MIN;

    double s = 0.0;
    double t = 0.0;

    if (a <= tiny && e <= tiny)
    {
        s = 0.0;
        t = 0.0;
    }
    else if (a <= tiny)
    {
        s = 0.0;
        t = clamp01(f/e);
    }
    else
    {
        const double c = d1.dot(r);
        if (e <= tiny)
        {
            t = 0.0;
            s = clamp01(-c/a);
        }
        else
        {
            const double b = d1.dot(d2);
            const double denom = a*e - b*b;

            if (denom > parallelSin2*a*e)
            {
                // Unique minimum of the unclamped lines, clamp s, then the
                // best t for it; if t clamps, re-solve s for that t. This is
                // the exact minimum of the convex quadratic on the square.
                s = clamp01((b*f - c*e)/denom);
                t = (b*s + f)/e;
                if (t < 0.0)
                {
                    t = 0.0;
                    s = clamp01(-c/a);
                }
                else if (t > 1.0)
                {
                    t = 1.0;
                    s = clamp01((b - c)/a);
                }
            }
            else
            {
                // Parallel: project B's ends onto A (fractions of A), take
                // the middle of the overlap with [0, 1], or A's nearer end
                const double tB0 = -c/a;
                const double tB1 = tB0 + b/a;
                const double lo = std::max(0.0, std::min(tB0, tB1));
                const double hi = std::min(1.0, std::max(tB0, tB1));
                if (lo <= hi)
                {
                    s = 0.5*(lo + hi);
                }
                else
                {
                    s = (std::max(tB0, tB1) < 0.0) ? 0.0 : 1.0;
                }
                // One alternating step: best t for s, then best s for t
                t = clamp01((b*s + f)/e);
                s = clamp01((b*t - c)/a);
            }
        }
    }

    ClosestPoints cp;
    cp.sA = s*A.l;
    cp.sB = t*B.l;
    cp.G = (B.x0 + t*d2) - (A.x0 + s*d1);
    return cp;
}


fiberCore::ClosestPoints fiberCore::closestPointToPlane
(
    const Segment& A,
    const Vector3& P,
    const Vector3& nw
)
{
    const double h0 = (A.x0 - P).dot(nw);
    const double h1 = (A.end() - P).dot(nw);

    // Parallel to the plane (ends at equal height to 1e-12 of the length):
    // the middle, so that the wall force has no moment about the centre
    double s;
    if (std::abs(h1 - h0) <= 1e-12*A.l)
    {
        s = 0.5*A.l;
    }
    else
    {
        s = (h0 < h1) ? 0.0 : A.l;
    }

    ClosestPoints cp;
    cp.sA = s;
    cp.sB = 0.0;
    const Vector3 x = A.at(s);
    cp.G = -((x - P).dot(nw))*nw;
    return cp;
}
