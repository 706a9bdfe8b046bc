/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::PairContact

Description
    Contact of two capsules (docs/model.md "Contacts" and "Coulomb
    friction"): excluded-volume force plus explicit, regularised Coulomb
    friction.

    - n = G/|G| from A to B (G from closestPoints). At full overlap
      (|G| < 1e-12 a) n is pA x pB, or any normal of pA when parallel.
    - Planar mode (par.planar on, 2-D meshes): n is the in-plane part of G,
      G - (G.n_p) n_p normalised (n_p the plane's normal). Where that part
      vanishes (below 1e-9 a: coplanar axes that cross, parallel axes at
      full overlap, or axes of two planes crossing in projection, where G
      lies along n_p) n is normal to one of the axes within the plane,
      chosen so that the segment that went through the other is pushed
      back (inPlaneNormal(); for a B poking through A: A's in-plane normal
      towards B's centre). Both 3-D fallbacks are out of the plane: for
      coplanar crossing axes pA x pB is +-n_p itself. The gap ratio keeps
      the 3-D distance |G|. Consequence: coplanar fibers cannot cross one
      another (docs/model.md "2-D planar mode").
    - Gap ratio h = (|G| - aA - aB)/a with a = max(aA, aB): |G|/a - 2 for
      two fibers, |G|/a - 1 for a fiber against a wall edge (radius 0).
    - Normal force F^ev(h) n on B, -F^ev(h) n on A.
    - Friction on A: F^f_A = -mu F^ev dv_t / sqrt(|dv_t|^2 + epsV^2),
      dv_t = (I - n n)(v_A(xc) - v_B(xc)), v(x) = v + w x (x - x0) with the
      velocities of the last solve (explicit); -F^f_A on B. The
      regularisation makes it smooth and zero at dv_t = 0 and within
      (epsV/|dv_t|)^2/2 of Coulomb for |dv_t| >> epsV.
    - All forces act at ONE point xc, the middle of the two surface points
      xA + aA n and xB - aB n (the midpoint of xA, xB for equal radii). The
      normal force has the same moment as at the axis points (same line of
      action); friction at a common point conserves angular momentum
      (forces and moments about any point cancel).

    Defaults: mu = 0 (friction off), epsV = 0.1 gdotRef l (a tenth of the
    typical sliding velocity gdotRef l of two segments in shear: there the
    friction is within 0.5 % of Coulomb). Explicit friction is a fixed-point
    iteration over steps; near sticking it is free of chatter only while
    mu F^ev < zeta epsV (zeta: segment drag coefficient), see
    docs/core-contact.md.

Usage
    ContactParameters par = ContactParameters::defaults(eta, gdotRef, l);
    par.mu = 0.3;
    addContactLoads(segments, v, w, pairs, par, loads);

    \table
        Property | Description                      | Required | Default
        mu       | Coulomb friction coefficient [-] | no       | 0
        epsV     | friction regularisation [m/s]    | no       | 0.1 gdotRef l
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_PairContact_H
#define fiberCore_PairContact_H

#include "contact/ExcludedVolume.H"
#include "contact/FrictionLaw.H"
#include "chain/SegmentLoads.H"
#include "neighbour/NeighbourPair.H"
#include "geometry/PlanarMode.H"

#include <algorithm>
#include <vector>

namespace fiberCore
{

//- Unit vector normal to p (deterministic)
Vector3 anyNormal(const Vector3& p);


struct ContactParameters
{
    //- Excluded-volume force law
    ExcludedVolume ev;

    //- Coulomb friction coefficient [-]
    double mu = 0.0;

    //- Friction regularisation velocity [m/s] (> 0)
    double epsV = 0.0;

    //- A friction law (not owned); null: regularised Coulomb with mu,
    //  epsV (mu = 0: no friction)
    const FrictionLaw* friction = nullptr;

    //- 2-D planar mode: contact normals in the plane (off by default)
    PlanarMode planar;

    //- Implicit contacts (docs/core-contact.md "Implicit contacts"): the
    //  normal force linearised in the segments' rates of the step
    //  (backward Euler, coefficient dt dF/dgap) and friction semi-implicit
    //  (secant coefficient of the last step's slip), both as a response
    //  in SegmentLoads for the partner's rates estimated by the pair's
    //  mean rate of the last step. Off: the explicit treatment
    bool implicit = false;

    //- The step the response is built for [s] (implicit only)
    double dt = 0.0;

    //- Contacts carry friction
    bool hasFriction() const
    {
        return friction || mu > 0.0;
    }

    //- The friction force f for the normal force fN and the relative
    //  velocity dv at a contact of unit normal n (its tangential part is
    //  the slip); false: no force
    bool frictionForce
    (
        const double fN,
        const Vector3& n,
        const Vector3& dv,
        Vector3& f
    ) const
    {
        const Vector3 dvt = dv - dv.dot(n)*n;
        return friction
            ? friction->force(fN, dvt, f)
            : regularisedCoulomb(mu, epsV, fN, dvt, f);
    }

    //- Semi-implicit friction: the secant coefficient |f|/|dv_t| of the
    //  law at the slip of dv [N s/m]; at zero slip the slope at a probe
    //  slip of 1e-9 epsV (regularised Coulomb: mu fN/epsV)
    double frictionCoefficient
    (
        const double fN,
        const Vector3& n,
        const Vector3& dv
    ) const
    {
        Vector3 dvt = dv - dv.dot(n)*n;
        double s = dvt.norm();
        if (!(s > 0.0))
        {
            s = std::max(1e-9*epsV, 1e-300);
            dvt = s*anyNormal(n);
        }
        Vector3 f;
        const bool on = friction
            ? friction->force(fN, dvt, f)
            : regularisedCoulomb(mu, epsV, fN, dvt, f);
        return on ? f.norm()/s : 0.0;
    }

    //- The documented defaults (see ExcludedVolume::defaults)
    static ContactParameters defaults(double eta, double gdotRef, double l);
};


struct PairContact
{
    //- False beyond the cut-off (then nothing else is set)
    bool active = false;

    //- Closest-point arc lengths on A and B
    double sA = 0.0;
    double sB = 0.0;

    //- Unit normal from A to B
    Vector3 n = Vector3::Zero();

    //- Point where the forces act [m]
    Vector3 point = Vector3::Zero();

    //- Excluded-volume force magnitude [N]
    double fN = 0.0;

    //- Total force on B (normal + friction) [N]; A receives -force
    //  (implicit: the normal force only)
    Vector3 force = Vector3::Zero();

    //- Normal stiffness -dF/d|G| [N/m]
    double kN = 0.0;

    //- Implicit: the geometric (tangential) stiffness F/|G| [N/m] of the
    //  turning normal, taken with a positive sign (docs/core-contact.md)
    double kT = 0.0;

    //- Implicit friction: secant coefficient |f|/|dv_t| at the slip of
    //  the given rates [N s/m] (0: none or explicit)
    double cT = 0.0;
};

//- The response coefficient matrix of a contact for a step dt (implicit):
//  factor (dt kN n n^T + (dt kT + cT) (I - n n)); factor 2 for a pair (Jacobi
//  estimate of the partner), 1 against a wall
Matrix3 contactResponse(const PairContact& pc, double dt, double factor);


//- Planar mode: the in-plane contact normal (from A to B) of two segments
//  whose axes cross, at arc lengths sA, sB (coplanar, or in projection
//  onto the plane of normal planar.n). The segment whose crossing point is
//  nearer one of its ends (relative to its length) is the one that went
//  through the other; it is pushed back, normal to the other's axis within
//  the plane, towards its own centre: the side of its longer part, so that
//  the shorter part passes. For B: n is the in-plane normal of A towards
//  B's centre (ties: this one); for A: minus the in-plane normal of B
//  towards A's centre. A centre on the other's axis line: the side its
//  direction points to.
Vector3 inPlaneNormal
(
    const Segment& A,
    const Segment& B,
    double sA,
    double sB,
    const PlanarMode& planar
);

//- Contact of A and B (B already shifted to its periodic image), with the
//  start-hinge and angular velocities of both
PairContact pairContact
(
    const Segment& A,
    const Segment& B,
    const Vector3& vA,
    const Vector3& wA,
    const Vector3& vB,
    const Vector3& wB,
    const ContactParameters& par
);

//- Add the contact forces of the listed pairs to loads (force, and moment
//  about each segment's start hinge). v and w are per-segment start-hinge
//  and angular velocities of the last solve; empty means at rest (no
//  friction). Pairs beyond the cut-off add nothing. Returns the number of
//  active contacts; largest (if given) gets the pair with the largest
//  normal force (for an overlap check: the overlap grows with it).
struct LargestContact
{
    double fN = 0.0;
    int i = -1;
    int j = -1;
};

//- Implicit (par.implicit): loads.resetResponse must have been called; the
//  response of each pair, 2 (dt kN n n + cT (I - n n)), acts on each
//  segment's velocity at the contact point relative to the pair's mean
//  velocity there in v, w (the last step's rates)

int addContactLoads
(
    const std::vector<Segment>& segments,
    const std::vector<Vector3>& v,
    const std::vector<Vector3>& w,
    const std::vector<NeighbourPair>& pairs,
    const ContactParameters& par,
    SegmentLoads& loads,
    LargestContact* largest = nullptr,
    std::vector<int>* active = nullptr
);

} // End namespace fiberCore

#endif
