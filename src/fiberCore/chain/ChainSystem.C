/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "chain/ChainSystem.H"
#include "bending/HingeBending.H"
#include <lapacke.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace fiberCore
{

const char* SolveStatus::message() const
{
    switch (code)
    {
        case SolveCode::ok: return "ok";
        case SolveCode::nonFinite: return "non-finite input or solution";
        case SolveCode::singular: return "singular chain system";
        case SolveCode::residual: return "constraint residual above tolerance";
        case SolveCode::notConverged:
            return "iteration of the implicit (bdf2) step did not converge";
    }
    return "unknown";
}


ChainSystem::ChainSystem(int maxSegments, ChainSolver s)
:
    solver(s)
{
    reserve(maxSegments);
}


void ChainSystem::reserve(int n)
{
    if (n <= capacity_)
    {
        return;
    }
    capacity_ = n;
    p.resize(n); l.resize(n); R.resize(n);
    Fc.assign(n, Vector3::Zero()); Tc.assign(n, Vector3::Zero());
    M.assign(n, Vector3::Zero()); c.assign(n, 0.0);
    v.resize(n); w.resize(n); X.resize(n);
    for (auto* m : {&Rvv_, &Rvw_, &Rwv_, &Rww_, &B_, &Ja_, &Jb_,
        &Kxv_, &Kxw_, &Wv_, &Ww_})
    {
        m->resize(n);
    }
    for (auto* u : {&bF_, &bT_, &vs_, &ws_, &Xs_, &gx_, &w0_})
    {
        u->resize(n);
    }
    cs_.resize(n);
    const int nu = 9*n;
    ab_.resize(size_t(3*11 + 1)*nu);
    rhs_.resize(nu);
    ipiv_.resize(nu);
}


SolveStatus ChainSystem::solve(int N, double eta, double a)
{
    SolveStatus st;
    if (N < 1 || N > capacity_)
    {
        // The inputs were filled for capacity() entries: a larger N is a bug
        throw std::length_error("ChainSystem::solve: N outside 1..capacity()");
    }

    // Reference velocity: largest load over the resistance scale
    double fMax = 0;
    double tMax = 0;
    bool implicit = false;
    bool finite = std::isfinite(eta) && std::isfinite(a) && eta > 0 && a > 0;
    for (int i = 0; i < N; ++i)
    {
        const Vector3 Mi = i > 0 ? M[i] : Vector3::Zero();
        const Vector3 Mn = i + 1 < N ? M[i + 1] : Vector3::Zero();
        bF_[i] = R[i].fF + Fc[i];
        bT_[i] = R[i].fT + Tc[i] + Mi - Mn;
        if (planar.on())
        {
            // Only in-plane forces and moments about the normal act (flow,
            // contact and wall loads, hinge moments alike)
            planar.keepInPlane(bF_[i]);
            planar.keepAlongNormal(bT_[i]);
        }
        fMax = std::max(fMax, bF_[i].cwiseAbs().maxCoeff());
        tMax = std::max(tMax, bT_[i].cwiseAbs().maxCoeff());
        implicit = implicit || (i > 0 && c[i] != 0);
        finite = finite && bF_[i].allFinite() && bT_[i].allFinite()
            && R[i].Rvv.allFinite() && R[i].Rvw.allFinite()
            && R[i].Rwv.allFinite() && R[i].Rww.allFinite()
            && std::isfinite(c[i]) && p[i].allFinite() && std::isfinite(l[i]);
    }
    if (!finite)
    {
        st.code = SolveCode::nonFinite;
        return st;
    }
    double U = std::max(fMax/(eta*a), tMax/(eta*a*a));
    if (U == 0)
    {
        U = 1;
    }
    st.Uref = U;

    const double sF = 1/(eta*a*U);
    const double sT = 1/(eta*a*a*U);
    for (int i = 0; i < N; ++i)
    {
        Rvv_[i] = R[i].Rvv/(eta*a);
        Rvw_[i] = R[i].Rvw/(eta*a*a);
        Rwv_[i] = R[i].Rwv/(eta*a*a);
        Rww_[i] = R[i].Rww/(eta*a*a*a);
        bF_[i] *= sF;
        bT_[i] *= sT;
        // w x (l p) = -(l p) x w = B w
        B_[i] = -skew((l[i]/a)*p[i]);
        cs_[i] = i > 0 ? c[i]/(eta*a*a*a) : 0;
        if (i > 0)
        {
            Ja_[i] = -bendingProjector(p[i - 1], p[i]);
            Jb_[i] = -Ja_[i];
        }
    }

    int info = 0;
    const bool solved = solver == ChainSolver::block
        ? solveBlock(N, implicit, info)
        : solveBanded(N, implicit, info);
    st.info = info;
    if (!solved)
    {
        st.code = SolveCode::singular;
        return st;
    }

    if (planar.on())
    {
        // The projection of the solution that keeps the constraint rows
        // exact. With every p_i in the plane the equations split into two
        // decoupled sets: (v in the plane, w along n, X in the plane) and
        // (v along n, w in the plane, X along n). Writing P = Id - n n^T,
        // Q = n n^T: P (w x p) = (Q w) x p and Q (w x p) = (P w) x p, so
        // the in-plane part of the closure v_{i+1} = v_i + w_i x l_i p_i
        // involves only (P v, Q w), the normal part only (Q v, P w); the
        // resistance blocks of an in-plane segment (Rvv, Rww keep the
        // split, Rvw = -Rwv maps Q w into the plane and P w onto n) and the
        // hinge blocks (Id - m m^T, m in the plane) couple the sets no
        // more. With the right-hand side projected the second set is
        // homogeneous and its solution zero: projecting v, X with P and w
        // with Q removes only round-off and leaves every in-plane
        // constraint row exactly as solved. Projecting v alone, or w onto
        // n without v into the plane, would leave a normal closure row
        // violated (P w x p != 0, or Q v_{i+1} != Q v_i). With w along n
        // the rotation keeps p in the plane (exactly for a coordinate
        // axis n: FiberStepper::move).
        for (int i = 0; i < N; ++i)
        {
            planar.keepInPlane(vs_[i]);
            planar.keepAlongNormal(ws_[i]);
            planar.keepInPlane(Xs_[i]);
        }
    }

    bool solFinite = true;
    for (int i = 0; i < N; ++i)
    {
        solFinite = solFinite && vs_[i].allFinite() && ws_[i].allFinite()
            && Xs_[i].allFinite();
    }
    if (!solFinite)
    {
        st.code = SolveCode::nonFinite;
        return st;
    }

    residuals(N, st);
    if (!(st.constraintResidual <= residualTol))
    {
        st.code = SolveCode::residual;
    }

    for (int i = 0; i < N; ++i)
    {
        v[i] = U*vs_[i];
        w[i] = (U/a)*ws_[i];
        X[i] = (eta*a*U)*Xs_[i];
    }
    return st;
}


bool ChainSystem::solveBlock(int N, bool implicit, int& info)
{
    if (!implicit)
    {
        return solveBlockExplicit(N, info);
    }
    // Tail of the chain beyond segment i: X_{i+1} = Kxv v_{i+1} + Kxw w_i + gx
    // and the implicit part of M_{i+1} = Kmv v_{i+1} + Kmw w_i + gm
    Matrix3 Kxv = Matrix3::Zero(), Kxw = Matrix3::Zero();
    Matrix3 Kmv = Matrix3::Zero(), Kmw = Matrix3::Zero();
    Vector3 gx = Vector3::Zero(), gm = Vector3::Zero();

    for (int i = N - 1; i >= 0; --i)
    {
        const Matrix3& B = B_[i];
        const double ci = cs_[i];

        // Torque balance of segment i with v_{i+1} = v_i + B w_i:
        // S w_i = h + Qv v_i + Qw w_{i-1}
        Matrix3 S = Rww_[i] - B*Kxv*B - B*Kxw + Kmv*B + Kmw;
        if (ci != 0)
        {
            S -= ci*Ja_[i];
        }
        const Matrix3 Qv = -Rwv_[i] + B*Kxv - Kmv;
        const Vector3 h = bT_[i] + B*gx - gm;

        bool invertible = false;
        double det = 0;
        Matrix3 Sinv;
        S.computeInverseAndDetWithCheck(Sinv, det, invertible,
            1e-300);
        if (!invertible || !std::isfinite(det))
        {
            info = i + 1;
            return false;
        }
        Wv_[i] = Sinv*Qv;
        w0_[i] = Sinv*h;
        Ww_[i] = ci != 0 ? Matrix3(Sinv*(ci*Jb_[i])) : Matrix3::Zero();

        // Force balance: X_i = X_{i+1} + Rvv v_i + Rvw w_i - bF_i
        const Matrix3 P = Rvw_[i] + Kxv*B + Kxw;
        Kxv_[i] = Rvv_[i] + Kxv + P*Wv_[i];
        Kxw_[i] = P*Ww_[i];
        gx_[i] = gx - bF_[i] + P*w0_[i];

        Kxv = Kxv_[i];
        Kxw = Kxw_[i];
        gx = gx_[i];
        if (ci != 0)
        {
            Kmv = ci*Ja_[i]*Wv_[i];
            Kmw = ci*(Ja_[i]*Ww_[i] + Jb_[i]);
            gm = ci*Ja_[i]*w0_[i];
        }
        else
        {
            Kmv.setZero();
            Kmw.setZero();
            gm.setZero();
        }
    }

    // Free end: X_1 = Kxv_1 v_1 + gx_1 = 0
    bool invertible = false;
    double det = 0;
    Matrix3 Kinv;
    Kxv_[0].computeInverseAndDetWithCheck(Kinv, det, invertible, 1e-300);
    if (!invertible || !std::isfinite(det))
    {
        info = N + 1;
        return false;
    }
    vs_[0] = -Kinv*gx_[0];
    Xs_[0].setZero();
    ws_[0] = Wv_[0]*vs_[0] + w0_[0];
    for (int i = 1; i < N; ++i)
    {
        vs_[i] = vs_[i - 1] + B_[i - 1]*ws_[i - 1];
        Xs_[i] = Kxv_[i]*vs_[i] + Kxw_[i]*ws_[i - 1] + gx_[i];
        ws_[i] = Wv_[i]*vs_[i] + Ww_[i]*ws_[i - 1] + w0_[i];
    }
    return true;
}


bool ChainSystem::solveBlockExplicit(int N, int& info)
{
    // solveBlock with every c_i = 0: Kxw, Kmv, Kmw, gm and Ww stay zero,
    // so their products (exact zeros) are left out; every other operation
    // is solveBlock's in its order, so the solution is the same to the bit
    // (up to the sign of a zero)
    Matrix3 Kxv = Matrix3::Zero();
    Vector3 gx = Vector3::Zero();

    for (int i = N - 1; i >= 0; --i)
    {
        const Matrix3& B = B_[i];
        const Matrix3 S = Rww_[i] - B*Kxv*B;
        const Matrix3 Qv = -Rwv_[i] + B*Kxv;
        const Vector3 h = bT_[i] + B*gx;

        bool invertible = false;
        double det = 0;
        Matrix3 Sinv;
        S.computeInverseAndDetWithCheck(Sinv, det, invertible,
            1e-300);
        if (!invertible || !std::isfinite(det))
        {
            info = i + 1;
            return false;
        }
        Wv_[i] = Sinv*Qv;
        w0_[i] = Sinv*h;

        const Matrix3 P = Rvw_[i] + Kxv*B;
        Kxv_[i] = Rvv_[i] + Kxv + P*Wv_[i];
        gx_[i] = gx - bF_[i] + P*w0_[i];

        Kxv = Kxv_[i];
        gx = gx_[i];
    }

    bool invertible = false;
    double det = 0;
    Matrix3 Kinv;
    Kxv_[0].computeInverseAndDetWithCheck(Kinv, det, invertible, 1e-300);
    if (!invertible || !std::isfinite(det))
    {
        info = N + 1;
        return false;
    }
    vs_[0] = -Kinv*gx_[0];
    Xs_[0].setZero();
    ws_[0] = Wv_[0]*vs_[0] + w0_[0];
    for (int i = 1; i < N; ++i)
    {
        vs_[i] = vs_[i - 1] + B_[i - 1]*ws_[i - 1];
        Xs_[i] = Kxv_[i]*vs_[i] + gx_[i];
        ws_[i] = Wv_[i]*vs_[i] + w0_[i];
    }
    return true;
}


bool ChainSystem::solveBanded(int N, bool implicit, int& info)
{
    const int n = 9*N - 3;
    const int kl = implicit ? 11 : 8;
    const int ku = kl;
    const int ldab = 2*kl + ku + 1;
    std::memset(ab_.data(), 0, sizeof(double)*size_t(ldab)*n);
    std::memset(rhs_.data(), 0, sizeof(double)*n);

    // Column-major band storage: A(r, c) at ab[kl + ku + r - c + c*ldab]
    auto put = [&](int r, int c0, const Matrix3& A, double sign)
    {
        for (int jj = 0; jj < 3; ++jj)
        {
            for (int ii = 0; ii < 3; ++ii)
            {
                ab_[kl + ku + (r + ii) - (c0 + jj) + size_t(c0 + jj)*ldab]
                    += sign*A(ii, jj);
            }
        }
    };
    const Matrix3 I = Matrix3::Identity();

    for (int i = 0; i < N; ++i)
    {
        const int b = 9*i;
        const bool last = (i == N - 1);
        // Force rows: -Rvv v - Rvw w + X_i - X_{i+1} = -bF
        put(b, b, Rvv_[i], -1);
        put(b, b + 3, Rvw_[i], -1);
        if (i > 0)
        {
            put(b, b - 3, I, 1);
        }
        if (!last)
        {
            put(b, b + 6, I, -1);
        }
        // Torque rows: -Rwv v - Rww w + B X_{i+1}
        //   + c_i (Ja_i w_i + Jb_i w_{i-1}) - c_{i+1}(Ja_{i+1} w_{i+1} + Jb_{i+1} w_i)
        put(b + 3, b, Rwv_[i], -1);
        put(b + 3, b + 3, Rww_[i], -1);
        if (!last)
        {
            put(b + 3, b + 6, B_[i], 1);
        }
        if (i > 0 && cs_[i] != 0)
        {
            put(b + 3, b + 3, Ja_[i], cs_[i]);
            put(b + 3, b - 6, Jb_[i], cs_[i]);
        }
        if (!last && cs_[i + 1] != 0)
        {
            put(b + 3, b + 12, Ja_[i + 1], -cs_[i + 1]);
            put(b + 3, b + 3, Jb_[i + 1], -cs_[i + 1]);
        }
        for (int k = 0; k < 3; ++k)
        {
            rhs_[b + k] = -bF_[i][k];
            rhs_[b + 3 + k] = -bT_[i][k];
        }
        // Constraint rows: v_i + B w_i - v_{i+1} = 0
        if (!last)
        {
            put(b + 6, b, I, 1);
            put(b + 6, b + 3, B_[i], 1);
            put(b + 6, b + 9, I, -1);
        }
    }

    info = LAPACKE_dgbsv(LAPACK_COL_MAJOR, n, kl, ku, 1, ab_.data(), ldab,
        ipiv_.data(), rhs_.data(), n);
    if (info != 0)
    {
        return false;
    }
    for (int i = 0; i < N; ++i)
    {
        const int b = 9*i;
        vs_[i] = Vector3(rhs_[b], rhs_[b + 1], rhs_[b + 2]);
        ws_[i] = Vector3(rhs_[b + 3], rhs_[b + 4], rhs_[b + 5]);
        Xs_[i] = i > 0
            ? Vector3(rhs_[b - 3], rhs_[b - 2], rhs_[b - 1])
            : Vector3::Zero();
    }
    return true;
}


void ChainSystem::residuals(int N, SolveStatus& st) const
{
    double rc = 0;
    double rb = 0;
    for (int i = 0; i < N; ++i)
    {
        const bool last = (i == N - 1);
        const Vector3 Xn = last ? Vector3::Zero() : Xs_[i + 1];
        const Vector3 rF = bF_[i] - Rvv_[i]*vs_[i] - Rvw_[i]*ws_[i]
            + Xs_[i] - Xn;
        Vector3 rT = bT_[i] - Rwv_[i]*vs_[i] - Rww_[i]*ws_[i] + B_[i]*Xn;
        if (i > 0 && cs_[i] != 0)
        {
            rT += cs_[i]*(Ja_[i]*ws_[i] + Jb_[i]*ws_[i - 1]);
        }
        if (!last && cs_[i + 1] != 0)
        {
            rT -= cs_[i + 1]*(Ja_[i + 1]*ws_[i + 1] + Jb_[i + 1]*ws_[i]);
        }
        rb = std::max({rb, rF.cwiseAbs().maxCoeff(), rT.cwiseAbs().maxCoeff()});
        if (!last)
        {
            const Vector3 rK = vs_[i] + B_[i]*ws_[i] - vs_[i + 1];
            rc = std::max(rc, rK.cwiseAbs().maxCoeff());
        }
    }
    st.constraintResidual = rc;
    st.balanceResidual = rb;
}

} // End namespace fiberCore
