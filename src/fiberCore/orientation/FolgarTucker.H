/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    fiberCore::FolgarTucker

Description
    The Folgar-Tucker equation for the second-order orientation tensor A
    (3x3, symmetric, trace 1) along a pathline with velocity gradient
    gradU(t), L_ij = du_i/dx_j (docs/model.md "Folgar-Tucker and the C_I
    fit"), and the least-squares fit of the interaction coefficient C_I
    (issue 10, section 4):

        dA/dt = W A - A W + lambda (D A + A D - 2 A4:D) + 2 C_I gdot (Id - 3 A)

    with W = (L - L^T)/2, D = (L + L^T)/2, gdot = sqrt(2 D:D) and the shape
    factor lambda = (rp^2 - 1)/(rp^2 + 1) of an effective aspect ratio rp.

    Closures for A4:D (Closure):
    - quadratic: A4:D = A (A:D); exact for a single orientation
      (A = p p^T, a delta distribution).
    - hybrid (Advani-Tucker): A4 = (1 - f) A4_lin + f A4_quad,
      f = 1 - 27 det A, with the linear closure
          A4_lin = -(1/35)(d_ij d_kl + d_ik d_jl + d_il d_jk)
                   + (1/7)(A_ij d_kl + A_ik d_jl + A_il d_jk
                           + A_kl d_ij + A_jl d_ik + A_jk d_il),
      exact for the isotropic state (f = 0) and, like the quadratic
      closure, for a single orientation (det A = 0, f = 1).
    Both closures overstate the steady A11 in simple shear against the
    closure-free (distribution-function) solution, so a C_I fitted through
    a closure is biased (it compensates the closure's error). The
    closure-free option is BrownianOrientation.H (an ensemble of
    orientations under Jeffery's equation and rotary diffusion).

    Planar (2-D) form, for runs in a plane with unit normal n (a non-zero
    planeNormal; zero: 3-D). With P = Id - n n^T, A in the plane (A n = 0,
    tr A = 1) and the in-plane gradient P L P:

        dA/dt = W A - A W + lambda (D A + A D - 2 A4:D) + 2 C_I gdot (P - 2 A)

    The diffusion term is rotary diffusion on the circle: for
    p = (cos phi, sin phi), d^2(p p^T)/dphi^2 = 2 P - 4 p p^T, so
    D_r d^2psi/dphi^2 gives dA/dt = D_r (2 P - 4 A) = 2 D_r (P - 2 A)
    with D_r = C_I gdot (3-D: the sphere's Laplacian on p p^T gives
    2 D_r (Id - 3 A)); A - P/2 decays as exp(-4 D_r t) (3-D: A - Id/3 as
    exp(-6 D_r t)). The planar closures: quadratic A (A:D); hybrid with
    the 2-D linear closure
        A4_lin = -(1/24)(P_ij P_kl + P_ik P_jl + P_il P_jk)
                 + (1/6)(A_ij P_kl + A_ik P_jl + A_il P_jk
                         + A_kl P_ij + A_jl P_ik + A_jk P_il),
    exact for the planar isotropic state A = P/2, and f = 1 - 4 det_2 A,
    det_2 A = ((tr A)^2 - tr(A^2))/2 the product of the in-plane
    eigenvalues (f = 0 at P/2, 1 for a single orientation).

    Integration: classical RK4 with nSteps fixed steps dt = (t1 - t0)/nSteps;
    an output time between two steps is reached by one shorter RK4 step from
    the step before it, which leaves the main trajectory unchanged (the
    output is the same whatever other output times are asked for). A is not
    re-symmetrised or re-normalised: trace and symmetry are preserved by the
    equation and the closures (tr(A4:D) = A:D for tr A = 1), and the tests
    check their round-off drift.

    The fit: minimise
        S(C_I) = sum_k ||A_FT(t_k; C_I) - A_k||_F^2
    over C_I in [0, CImax]. C_I is the only unknown (A0, gradU(t), lambda
    and the closure are given), so this is a 1-D problem: a coarse scan of
    nScan + 1 equally spaced points brackets the best minimum (robust when
    S is not unimodal on the whole interval), then golden-section search on
    the two neighbouring intervals to |b - a| <= relTol (|C_I| + 1e-3 CImax)
    (relative tolerance, with an absolute floor so that a minimum at the
    bound C_I = 0 is found too). Each evaluation of S is one integration.

Usage
    using namespace fiberCore;
    const double lambda = FolgarTucker::shapeFactor(10.0);
    auto L = [](double) { Matrix3 g = Matrix3::Zero(); g(0, 1) = 1; return g; };
    std::vector<double> t = {1, 2, 5};
    auto A = FolgarTucker::integrate(Matrix3::Identity()/3, L, 0, 5, 500,
        0.005, lambda, FolgarTucker::Closure::hybrid, t);
    FolgarTucker::FitResult r = FolgarTucker::fitCI(t, A,
        Matrix3::Identity()/3, L, 0, 500, lambda,
        FolgarTucker::Closure::hybrid);
    // r.CI, r.residual

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_FolgarTucker_H
#define fiberCore_FolgarTucker_H

#include "geometry/Segment.H"
#include <functional>
#include <vector>

namespace fiberCore
{
namespace FolgarTucker
{

//- Closure for A4:D
enum class Closure
{
    quadratic,
    hybrid
};

//- Velocity gradient along the pathline, L_ij = du_i/dx_j at time t
using VelocityGradient = std::function<Matrix3(double)>;

//- Model orientation tensors at the fit's times for a given C_I
using OrientationModel = std::function<std::vector<Matrix3>(double CI)>;

//- Shape factor lambda = (rp^2 - 1)/(rp^2 + 1)
double shapeFactor(double rp);

//- A4:D from the closure, D symmetric (3-D)
Matrix3 closeA4D(const Matrix3& A, const Matrix3& D, Closure closure);

//- A4:D from the planar closure (plane normal n, unit), D symmetric and
//  in the plane
Matrix3 closeA4DPlanar
(
    const Matrix3& A,
    const Matrix3& D,
    const Vector3& n,
    Closure closure
);

//- dA/dt of the Folgar-Tucker equation; planeNormal non-zero: the planar
//  form in the plane normal to it (gradU projected into the plane)
Matrix3 rate
(
    const Matrix3& A,
    const Matrix3& gradU,
    double CI,
    double lambda,
    Closure closure,
    const Vector3& planeNormal = Vector3::Zero()
);

//- One classical RK4 step of size dt from (t, A)
Matrix3 rk4Step
(
    const Matrix3& A,
    const VelocityGradient& gradU,
    double t,
    double dt,
    double CI,
    double lambda,
    Closure closure,
    const Vector3& planeNormal = Vector3::Zero()
);

//- A at the output times outTimes (non-decreasing, in [t0, t1]), from A0
//  at t0, RK4 with nSteps fixed steps over [t0, t1]
std::vector<Matrix3> integrate
(
    const Matrix3& A0,
    const VelocityGradient& gradU,
    double t0,
    double t1,
    int nSteps,
    double CI,
    double lambda,
    Closure closure,
    const std::vector<double>& outTimes,
    const Vector3& planeNormal = Vector3::Zero()
);

//- Sum of squared Frobenius norms sum_k ||A_k - B_k||_F^2
double squaredResidual
(
    const std::vector<Matrix3>& A,
    const std::vector<Matrix3>& B
);

//- Result of the C_I fit
struct FitResult
{
    //- Fitted interaction coefficient
    double CI = 0;

    //- S(C_I) = sum_k ||A_FT(t_k; C_I) - A_k||_F^2 at the fit
    double residual = 0;

    //- Number of integrations (evaluations of S)
    int nEvaluations = 0;
};

//- Least-squares fit of C_I in [0, CImax] to measured A_k at times t_k
//  (non-decreasing, >= t0); the model is integrated from A0 at t0 to the
//  last t_k with nSteps RK4 steps
FitResult fitCI
(
    const std::vector<double>& times,
    const std::vector<Matrix3>& Ameasured,
    const Matrix3& A0,
    const VelocityGradient& gradU,
    double t0,
    int nSteps,
    double lambda,
    Closure closure,
    double CImax = 0.1,
    double relTol = 1e-7,
    int nScan = 10,
    const Vector3& planeNormal = Vector3::Zero()
);

//- The same fit for any model of A(t_k; C_I) (e.g. the closure-free
//  BrownianOrientation ensemble): minimise
//  S(C_I) = sum_k ||model(C_I)[k] - A_k||_F^2 over [0, CImax]
FitResult fitCI
(
    const std::vector<Matrix3>& Ameasured,
    const OrientationModel& model,
    double CImax = 0.1,
    double relTol = 1e-7,
    int nScan = 10
);

//- Sensitivity ||s|| = sqrt(sum_k ||dA_k/dC_I||_F^2) at C_I (one-sided
//  difference of step h at C_I = 0, central otherwise): the linearised
//  fit moves C_I by <s, N>/||s||^2 <= ||N||/||s|| for data errors N
double sensitivity(const OrientationModel& model, double CI, double h);

//- Noise floor of a fit: the smallest C_I in [0, CImax] at which the
//  model departs from its C_I = 0 solution by 2 sqrt(S0),
//  ||A(C_I) - A(0)|| = 2 sqrt(S0), S0 = S(0) of the data (CImax if it
//  never does). Any C_I the fit prefers to 0 (S(C_I) <= S0) has, by the
//  triangle inequality, ||A(C_I) - A(0)|| <= sqrt(S(C_I)) + sqrt(S0) <=
//  2 sqrt(S0): where ||A(C) - A(0)|| grows with C it lies below the
//  floor. Scan of nScan + 1 points, then bisection to relTol CImax
double noiseFloor
(
    const OrientationModel& model,
    double S0,
    double CImax,
    int nScan = 20,
    double relTol = 1e-6
);

} // End namespace FolgarTucker
} // End namespace fiberCore

#endif
