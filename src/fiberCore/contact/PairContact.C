/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "contact/PairContact.H"
#include "geometry/ClosestPoints.H"

#include <algorithm>
#include <cmath>

fiberCore::ContactParameters fiberCore::ContactParameters::defaults
(
    double eta,
    double gdotRef,
    double l
)
{
    ContactParameters par;
    par.ev = ExcludedVolume::defaults(eta, gdotRef, l);
    par.mu = 0.0;
    par.epsV = 0.1*gdotRef*l;
    return par;
}


fiberCore::Vector3 fiberCore::anyNormal(const Vector3& p)
{
    // Cross with the coordinate axis least aligned with p
    int k = 0;
    const Vector3 q = p.cwiseAbs();
    if (q[1] < q[k]) k = 1;
    if (q[2] < q[k]) k = 2;
    Vector3 e = Vector3::Zero();
    e[k] = 1.0;
    const Vector3 m = p.cross(e);
    const double nm = m.norm();
    return (nm > 0.0) ? Vector3(m/nm) : Vector3(1.0, 0.0, 0.0);
}


fiberCore::Vector3 fiberCore::inPlaneNormal
(
    const Segment& A,
    const Segment& B,
    const double sA,
    const double sB,
    const PlanarMode& planar
)
{
    // The in-plane unit normal of the axis of S, pointing to the side of
    // the point c (on S's axis line: the side d points to)
    auto sideNormal = [&planar]
    (
        const Segment& S,
        const Vector3& c,
        const Vector3& d
    )
    {
        Vector3 m = planar.n.cross(planar.inPlane(S.p));
        const double nm = m.norm();
        m = nm > 0.0 ? Vector3(m/nm) : anyNormal(planar.n);
        double side = m.dot(c - S.centre());
        if (side == 0.0)
        {
            side = m.dot(d);
        }
        return side < 0.0 ? Vector3(-m) : m;
    };

    // The segment whose crossing point lies nearer one of its ends (as a
    // fraction of its length) is the one that went through: it is pushed
    // back across the other's axis, normal to that axis, towards its own
    // centre (the side of its longer part, so that the shorter part has to
    // pass). Ties: B is pushed off A
    const double eA = std::min(sA, A.l - sA)/std::max(A.l, 1e-300);
    const double eB = std::min(sB, B.l - sB)/std::max(B.l, 1e-300);
    if (eB <= eA)
    {
        return sideNormal(A, B.centre(), B.p);          // force +F n on B
    }
    return -sideNormal(B, A.centre(), A.p);             // force -F n on A
}


fiberCore::PairContact fiberCore::pairContact
(
    const Segment& A,
    const Segment& B,
    const Vector3& vA,
    const Vector3& wA,
    const Vector3& vB,
    const Vector3& wB,
    const ContactParameters& par
)
{
    PairContact pc;
    const double a = std::max(A.a, B.a);
    const ClosestPoints cp = closestPoints(A, B);
    const double dist = cp.G.norm();
    const double h = (dist - A.a - B.a)/a;
    if (!(h < par.ev.hCut))
    {
        return pc;
    }

    pc.active = true;
    pc.sA = cp.sA;
    pc.sB = cp.sB;

    // Normal: G/|G|, or at full overlap a direction normal to both axes
    if (par.planar.on())
    {
        // In the plane: G's in-plane part, or where it vanishes (coplanar
        // axes crossing, or G along the plane's normal) the in-plane normal
        // that pushes the segment that went through back. 1e-9 a: far
        // above the round-off of G's in-plane part at a crossing (~1e-16
        // of the coordinates)
        const Vector3 Gp = par.planar.inPlane(cp.G);
        const double dp = Gp.norm();
        pc.n = dp > 1e-9*a
          ? Vector3(Gp/dp) : inPlaneNormal(A, B, cp.sA, cp.sB, par.planar);
    }
    else if (dist > 1e-12*a)
    {
        pc.n = cp.G/dist;
    }
    else
    {
        const Vector3 c = A.p.cross(B.p);
        const double nc = c.norm();
        pc.n = (nc > 1e-6) ? Vector3(c/nc) : anyNormal(A.p);
    }

    // Common force point: middle of the two surface points
    const Vector3 xA = A.at(cp.sA);
    pc.point = xA + (A.a + 0.5*(dist - A.a - B.a))*pc.n;

    pc.fN = par.ev.force(h);
    pc.force = pc.fN*pc.n;
    const Vector3 dv =
        (vA + wA.cross(pc.point - A.x0))
      - (vB + wB.cross(pc.point - B.x0));
    // Implicit: the stiffness over the approach of one step at the last
    // step's rates (dv.n > 0: closing)
    pc.kN = par.implicit
      ? par.ev.responseStiffness(h, std::max(dv.dot(pc.n), 0.0)*par.dt/a, a)
      : par.ev.stiffness(h, a);
    if (par.implicit)
    {
        // The normal turns by the tangential relative move over |G|; the
        // force F n then changes by F/|G| times that move (|G| >= a: at
        // deep overlap the turn is bounded by the contact's own size)
        pc.kT = pc.fN/std::max(dist, a);
    }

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
                // Friction on A opposes A's slip; B gets the opposite
                pc.force += f;
            }
        }
    }
    return pc;
}


fiberCore::Matrix3 fiberCore::contactResponse
(
    const PairContact& pc,
    const double dt,
    const double factor
)
{
    const Matrix3 nn = pc.n*pc.n.transpose();
    return factor
       *(dt*pc.kN*nn + (dt*pc.kT + pc.cT)*(Matrix3::Identity() - nn));
}


int fiberCore::addContactLoads
(
    const std::vector<Segment>& segments,
    const std::vector<Vector3>& v,
    const std::vector<Vector3>& w,
    const std::vector<NeighbourPair>& pairs,
    const ContactParameters& par,
    SegmentLoads& loads,
    LargestContact* largest,
    std::vector<int>* active
)
{
    if (active)
    {
        active->clear();
    }
    const bool moving = !v.empty() && !w.empty();
    const Vector3 zero = Vector3::Zero();
    int nActive = 0;
    for (const NeighbourPair& pr : pairs)
    {
        const Segment& A = segments[pr.i];
        Segment B = segments[pr.j];
        B.x0 += pr.shift;
        // Bounding spheres first: the axes are at least |centre distance|
        // - (lA + lB)/2 apart, so beyond the cut-off distance plus that
        // (and 1e-9 of it for the rounding of closestPoints) the pair is
        // inactive in pairContact too. The list holds the pairs within
        // cut-off + skin: most of those are rejected here, at a tenth of
        // the closest-point computation's cost
        const double reach = (0.5*(A.l + B.l) + A.a + B.a
          + par.ev.hCut*std::max(A.a, B.a))*(1.0 + 1e-9);
        if ((B.centre() - A.centre()).squaredNorm() > reach*reach)
        {
            continue;
        }
        const PairContact pc = pairContact
        (
            A, B,
            moving ? v[pr.i] : zero, moving ? w[pr.i] : zero,
            moving ? v[pr.j] : zero, moving ? w[pr.j] : zero,
            par
        );
        if (pc.active)
        {
            ++nActive;
            if (active)
            {
                active->push_back(int(&pr - pairs.data()));
            }
            // Arms about each start hinge; B's arm uses its shifted hinge
            loads.add(pr.i, pc.point - A.x0, -pc.force);
            loads.add(pr.j, pc.point - B.x0, pc.force);
            if (par.implicit)
            {
                // Both sides respond to their own velocity at the point
                // relative to the pair's mean there (the partner's rate
                // of this step is estimated as mirror image of the own
                // about the last step's mean: factor 2)
                const Vector3 rA = pc.point - A.x0;
                const Vector3 rB = pc.point - B.x0;
                const Vector3 uRef = moving
                  ? Vector3
                    (
                        0.5*(v[pr.i] + w[pr.i].cross(rA)
                      + v[pr.j] + w[pr.j].cross(rB))
                    )
                  : zero;
                const Matrix3 C = contactResponse(pc, par.dt, 2.0);
                loads.addResponse(pr.i, rA, C, uRef);
                loads.addResponse(pr.j, rB, C, uRef);
            }
            if (largest && pc.fN > largest->fN)
            {
                *largest = {pc.fN, pr.i, pr.j};
            }
        }
    }
    return nActive;
}
