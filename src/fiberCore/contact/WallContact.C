/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "contact/WallContact.H"
#include "geometry/ClosestPoints.H"

#include <algorithm>
#include <cmath>

fiberCore::PairContact fiberCore::wallPlaneContact
(
    const Segment& A,
    const Vector3& vA,
    const Vector3& wA,
    const WallPlane& wall,
    const ContactParameters& par
)
{
    PairContact pc;
    const ClosestPoints cp = closestPointToPlane(A, wall.point, wall.normal);
    const Vector3 x = A.at(cp.sA);
    const double d = (x - wall.point).dot(wall.normal);

    // Clamp at d = 0: beyond the plane the push stays the full-contact one
    const double h = std::max(d, 0.0)/A.a - 1.0;
    if (!(h < par.ev.hCut))
    {
        return pc;
    }
    pc.active = true;
    pc.sA = cp.sA;
    pc.n = wall.normal;
    pc.point = x + cp.G;
    pc.fN = par.ev.force(h);
    pc.force = pc.fN*wall.normal;
    // (behind the plane the push is constant: no stiffness; implicit: over
    // the approach of one step at the last step's rates)
    const Vector3 dv = vA + wA.cross(pc.point - A.x0) - wall.velocity;
    const double dh = std::max(-dv.dot(pc.n), 0.0)*par.dt/A.a;
    pc.kN = d > 0.0
      ? (par.implicit ? par.ev.responseStiffness(h, dh, A.a)
          : par.ev.stiffness(h, A.a))
      : 0.0;

    if (par.hasFriction())
    {
        if (par.implicit)
        {
            pc.cT = par.frictionCoefficient(pc.fN, pc.n, dv);
        }
        else
        {
            Vector3 f;
            if (par.frictionForce(pc.fN, pc.n, dv, f))
            {
                pc.force -= f;
            }
        }
    }
    return pc;
}


int fiberCore::addWallLoads
(
    const std::vector<Segment>& segments,
    const std::vector<Vector3>& v,
    const std::vector<Vector3>& w,
    const std::vector<WallPlane>& planes,
    const std::vector<Segment>& edges,
    const ContactParameters& par,
    SegmentLoads& loads
)
{
    const bool moving = !v.empty() && !w.empty();
    const Vector3 zero = Vector3::Zero();
    int nActive = 0;
    for (std::size_t k = 0; k < segments.size(); ++k)
    {
        const Segment& A = segments[k];
        const Vector3 vk = moving ? v[k] : zero;
        const Vector3 wk = moving ? w[k] : zero;

        for (const WallPlane& wall : planes)
        {
            const PairContact pc = wallPlaneContact(A, vk, wk, wall, par);
            if (pc.active)
            {
                ++nActive;
                loads.add(k, pc.point - A.x0, pc.force);
                if (par.implicit)
                {
                    loads.addResponse(k, pc.point - A.x0,
                        contactResponse(pc, par.dt, 1.0), wall.velocity);
                }
            }
        }

        if (edges.empty())
        {
            continue;
        }
        const double range = par.ev.cutoffDistance(A.a, 0.0, A.a);
        const Vector3 lo = A.x0.cwiseMin(A.end()).array() - range;
        const Vector3 hi = A.x0.cwiseMax(A.end()).array() + range;
        for (const Segment& E : edges)
        {
            const Vector3 elo = E.x0.cwiseMin(E.end());
            const Vector3 ehi = E.x0.cwiseMax(E.end());
            if ((elo.array() > hi.array()).any() || (ehi.array() < lo.array()).any())
            {
                continue;
            }
            const PairContact pc = pairContact(A, E, vk, wk, zero, zero, par);
            if (pc.active)
            {
                ++nActive;
                loads.add(k, pc.point - A.x0, -pc.force);
                if (par.implicit)
                {
                    loads.addResponse(k, pc.point - A.x0,
                        contactResponse(pc, par.dt, 1.0), zero);
                }
            }
        }
    }
    return nActive;
}
