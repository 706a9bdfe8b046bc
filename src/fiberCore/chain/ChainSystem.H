/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::ChainSystem

Description
    Assembles and solves the force/torque balances and hinge constraints of
    one chain of N segments (docs/model.md "Unknowns and balance
    equations") for the start-hinge velocities v_i, angular velocities w_i
    and constraint forces X_i (X_1 = X_{N+1} = 0), 9N - 3 unknowns:
        force   fF_i + Fc_i - Rvv v_i - Rvw w_i + X_i - X_{i+1} = 0
        torque  fT_i + Tc_i + M_i - M_{i+1} - Rwv v_i - Rww w_i
                - (l_i p_i) x X_{i+1} = 0
        hinge   v_i + w_i x (l_i p_i) - v_{i+1} = 0
    with, for implicit bending, M_i -> M_i + c_i (Ja_i w_i + Jb_i w_{i-1})
    (bending/HingeBending.H).

    Non-dimensional form: lengths by a, viscosity by etaRef, velocities by
    Uref, forces by etaRef a Uref, moments by etaRef a^2 Uref, angular
    velocities by Uref/a. Uref is chosen so that the largest right-hand
    side entry is 1; residuals are then relative to the loading.

    Two solvers, tested against each other:
      - block (default): O(N) recursive elimination from the free end with
        3x3 blocks. The tail i..N of the chain answers the motion of hinge
        i (and w_{i-1} through the implicit moment) affinely:
            X_i = Kxv_i v_i + Kxw_i w_{i-1} + gx_i,
        segment i is eliminated by one 3x3 solve for w_i; X_1 = 0 gives v_1
        and a forward sweep gives the rest.
      - banded: the (v_i, w_i, X_{i+1}) ordered band matrix, kl = ku = 8
        (11 with implicit bending), LAPACKE_dgbsv (dgbtrf + dgbtrs).
    After each solve the non-dimensional residuals are evaluated from the
    equations themselves (not from the factorisation).

    Planar mode (planar.on(), 2-D meshes; docs/model.md "2-D planar mode"):
    the right-hand side is projected before the scaling, every force into
    the plane and every moment onto its normal n, and the solution after
    it, v and X in the plane, w along n; the directions p must lie in the
    plane. The solve then is the planar problem's (the residuals are
    evaluated on the projected solution). Off: not a single operation of
    the 3-D solve changes.

    Storage is allocated once for maxSegments (grows if a longer chain
    comes); solve() does not allocate.

Usage
    ChainSystem sys(64);
    for (i) { sys.p[i] = ..; sys.l[i] = ..; sys.R[i] = ..; sys.Fc[i] = ..;
              sys.Tc[i] = ..; sys.M[i] = ..; sys.c[i] = ..; }
    SolveStatus st = sys.solve(N, eta, a);
    if (!st.ok()) ...;  // sys.v[i], sys.w[i], sys.X[i]

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_ChainSystem_H
#define fiberCore_ChainSystem_H

#include "hydrodynamics/HydrodynamicModel.H"
#include "geometry/PlanarMode.H"
#include <vector>

namespace fiberCore
{

//- O(N) block elimination (default) or LAPACK dgbsv
enum class ChainSolver
{
    block,
    banded
};

//- Outcome of a solve
enum class SolveCode
{
    ok,
    nonFinite,      // input (or eta <= 0) or solution has inf/nan
    singular,       // a pivot/block was singular
    residual,       // constraint residual above tolerance
    notConverged    // an iterated (bdf2) step missed its tolerance
};

//- Outcome and residuals of a solve (SI Uref)
struct SolveStatus
{
    SolveCode code = SolveCode::ok;

    //- LAPACK info or the segment whose block failed
    int info = 0;

    //- Max non-dimensional hinge-constraint residual
    double constraintResidual = 0;

    //- Max non-dimensional force/torque balance residual
    double balanceResidual = 0;

    //- Reference velocity used for the scaling [m/s]
    double Uref = 0;

    //- Iterations of an iterated step (BDF2Integrator; 0: one-pass
    //  schemes)
    int iterations = 0;

    //- Last change between two iterates of that step [rad]
    double iterationChange = 0;

    bool ok() const
    {
        return code == SolveCode::ok;
    }

    //- Text for error messages
    const char* message() const;
};


class ChainSystem
{
public:

    // Inputs, index i = 0..N-1 (filled by the caller)

        //- Directions and lengths
        std::vector<Vector3> p;
        std::vector<double> l;

        //- Hydrodynamic resistance (HydrodynamicModel::resistance)
        std::vector<SegmentResistance> R;

        //- External force and moment about x_i (SegmentLoads)
        std::vector<Vector3> Fc;
        std::vector<Vector3> Tc;

        //- Bending moment through hinge i on segment i (M[0] unused = 0)
        std::vector<Vector3> M;

        //- Implicit bending coefficient of hinge i [N m s] (0: explicit)
        std::vector<double> c;


    // Outputs (SI)

        std::vector<Vector3> v;
        std::vector<Vector3> w;

        //- X[i]: force of segment i-1 on segment i (X[0] = 0)
        std::vector<Vector3> X;


    //- Workspace for chains up to maxSegments
    explicit ChainSystem(int maxSegments, ChainSolver solver = ChainSolver::block);

    //- Grow the workspace (no-op if large enough)
    void reserve(int maxSegments);

    int capacity() const
    {
        return capacity_;
    }

    ChainSolver solver = ChainSolver::block;

    //- Tolerance on the non-dimensional constraint residual
    double residualTol = 1e-10;

    //- 2-D planar mode (off by default)
    PlanarMode planar;

    //- Solve the first N segments' system; etaRef [Pa s], a = d/2 [m].
    //  N must be 1..capacity() (std::length_error otherwise)
    SolveStatus solve(int N, double etaRef, double a);

private:

    int capacity_ = 0;

    // Scaled data
    std::vector<Matrix3> Rvv_, Rvw_, Rwv_, Rww_, B_, Ja_, Jb_;
    std::vector<Vector3> bF_, bT_;
    std::vector<double> cs_;

    // Scaled solution
    std::vector<Vector3> vs_, ws_, Xs_;

    // Block recursion storage
    std::vector<Matrix3> Kxv_, Kxw_, Wv_, Ww_;
    std::vector<Vector3> gx_, w0_;

    // Banded storage
    std::vector<double> ab_;
    std::vector<double> rhs_;
    std::vector<int> ipiv_;

    bool solveBlock(int N, bool implicit, int& info);
    //- solveBlock without the implicit-bending terms (every c_i = 0)
    bool solveBlockExplicit(int N, int& info);
    bool solveBanded(int N, bool implicit, int& info);
    void residuals(int N, SolveStatus& st) const;
};

} // End namespace fiberCore

#endif
