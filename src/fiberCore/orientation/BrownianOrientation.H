/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    fiberCore::BrownianOrientation

Description
    The closure-free option of the Folgar-Tucker fit (docs/model.md
    "Folgar-Tucker and the C_I fit"): the orientation distribution psi(p, t)
    itself, as an ensemble of unit vectors p (a Brownian-configuration
    method), each moved by Jeffery's equation and rotary diffusion with
    coefficient D_r(t):

        dp = [W p + lambda (D p - (p.D p) p)] dt  +  rotary diffusion,

    whose density obeys the Fokker-Planck (Folgar-Tucker) equation
    dpsi/dt = -div_S(psi pdot) + D_r lap_S psi on the sphere (3-D) or the
    circle (planeNormal non-zero: the plane normal to it, gradU projected
    into the plane). With D_r = C_I gdot this is the equation that the
    closures approximate; A = <p p^T> over the ensemble needs no closure.

    In Ito form on the sphere the diffusion is
        dp = -(d - 1) D_r p dt + sqrt(2 D_r) (Id - p p^T) dW,   d = 3 (2),
    the drift -(d - 1) D_r p being what keeps |p| = 1. The scheme is Lie
    splitting per step h:
    1. Jeffery: one classical RK4 step with gradU at t, t + h/2, t + h,
       then p normalised (RK4 keeps |p| to O(h^5); the exact flow keeps it
       to 1). With D_r = 0 the ensemble is the RK4 Jeffery solution of each
       member: at C_I = 0 the model is exactly (to RK4) the Jeffery average
       of the initial orientations.
    2. Diffusion with D = D_r(t + h/2):
       - 2-D: the in-plane angle moves by sqrt(2 D h) xi, xi ~ N(0, 1):
         Brownian motion on the circle, exact in distribution;
       - 3-D: p <- (p + sqrt(2 D h) (Id - p p^T) xi)/|...|, xi ~ N(0, Id):
         the normalisation supplies the Ito drift, E[dp] = -2 D h p +
         O((D h)^2) (E|(Id - p p^T) xi|^2 = 2), so the step is weak first
         order.
    The splitting and the 3-D diffusion step are weak first order: the
    bias of <p p^T> is O(h (gdot + D_r)) D_r t, measured by halving h in
    the tests. The sampling error of A with M independent members is
    ~ sqrt(var(p_i p_j)/M) <= 0.5/sqrt(M).

    Common random numbers: the normal deviates come from a fixed seed in
    a fixed order (step, member), independent of D_r, so that an ensemble
    run for two C_I differs only through sqrt(2 C_I gdot h) xi: the fit's
    S(C_I) is a smooth function of C_I (no sampling noise between two
    evaluations). Box-Muller on std::mt19937_64 (both deterministic
    across platforms).

    Antithetic pairs (Options::antithetic, default): each initial
    orientation p0_i (weight w_i) is carried by `replicas` pairs of members
    (weight w_i/(2 replicas)), the second of a pair driven by -xi where the
    first has xi. The ensemble mean is then an even function of
    sqrt(2 D_r h) xi, i.e. of C_I itself: smooth at C_I = 0 too (a single
    member's first-order term is ~ sqrt(C_I) xi, and its mean over a
    finite ensemble, O(sqrt(C_I/M)), would give S(C_I) an infinite slope
    at 0). Without pairs, `replicas` single members. With D_r = 0 the
    members of an orientation stay equal.

Usage
    std::vector<Vector3> p0 = ...;          // measured fibers' directions
    std::vector<double> w(p0.size(), 1.0);  // e.g. segment lengths
    BrownianOrientation::Options o;
    o.lambda = FolgarTucker::shapeFactor(10.0);
    o.replicas = 64;
    auto A = BrownianOrientation::integrate(p0, w, L,
        [&](double t) { return 0.005*BrownianOrientation::shearRate(L(t)); },
        0, times, o);

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_BrownianOrientation_H
#define fiberCore_BrownianOrientation_H

#include "orientation/FolgarTucker.H"
#include <cstdint>
#include <functional>
#include <vector>

namespace fiberCore
{
namespace BrownianOrientation
{

//- Rotary diffusion coefficient D_r(t) [1/s]
using Diffusivity = std::function<double(double)>;

struct Options
{
    //- Shape factor of Jeffery's equation
    double lambda = 1;

    //- Plane normal (non-zero: the planar, 2-D, form)
    Vector3 planeNormal = Vector3::Zero();

    //- Members per initial orientation (antithetic: pairs of members)
    int replicas = 1;

    //- Antithetic pairs: the second member of a pair takes -xi where the
    //  first takes xi, so that A(C_I) is even in sqrt(C_I), i.e. smooth
    //  in C_I also at C_I = 0 (without pairs the ensemble mean has a term
    //  ~ sqrt(C_I)/sqrt(M), whose slope is infinite at 0)
    bool antithetic = true;

    //- Largest step h [s]; each interval between output times is split
    //  into equal steps no larger than this
    double maxStep = 1e-2;

    //- Seed of the normal deviates
    std::uint64_t seed = 1;
};

//- Shear rate gdot = sqrt(2 D:D) of L (planeNormal non-zero: of P L P)
double shearRate
(
    const Matrix3& gradU,
    const Vector3& planeNormal = Vector3::Zero()
);

//- Jeffery rate W p + lambda (D p - (p.D p) p)
Vector3 jefferyRate(const Vector3& p, const Matrix3& gradU, double lambda);

//- A = sum_m w_m p_m p_m^T / sum_m w_m at the output times outTimes
//  (non-decreasing, >= t0), from the orientations p0 (normalised here;
//  with planeNormal projected into the plane first) with weights w at t0
std::vector<Matrix3> integrate
(
    const std::vector<Vector3>& p0,
    const std::vector<double>& w,
    const FolgarTucker::VelocityGradient& gradU,
    const Diffusivity& Dr,
    double t0,
    const std::vector<double>& outTimes,
    const Options& options
);

//- The closure-free Folgar-Tucker model for the fit: D_r = C_I gdot(t)
FolgarTucker::OrientationModel model
(
    const std::vector<Vector3>& p0,
    const std::vector<double>& w,
    const FolgarTucker::VelocityGradient& gradU,
    double t0,
    const std::vector<double>& outTimes,
    const Options& options
);

} // End namespace BrownianOrientation
} // End namespace fiberCore

#endif
