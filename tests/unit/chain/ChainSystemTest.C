/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Chain system (MODEL.md "Unknowns and balance equations"): the O(N)
    block elimination against LAPACK dgbsv on random bent chains with
    random flows, loads and implicit bending; residuals after every solve;
    uniform flow and rigid rotation; external loads; failure status.

    Tolerances: both solvers are direct; their answers differ by rounding
    amplified by the condition number. Non-dimensional entries are O(1) to
    O((l/a)^3) ~ 1e3 for the chains here, so agreement to 1e-9 relative to
    the largest unknown and residuals < 1e-10 (the MODEL.md requirement)
    leave several orders of margin over eps * cond ~ 1e-16 * 1e4.

\*---------------------------------------------------------------------------*/

#include "chain/ChainSystem.H"
#include "integrate/FiberStepper.H"
#include "hydrodynamics/BeadChain.H"
#include "hydrodynamics/SlenderBody.H"
#include "flow/AnalyticFlows.H"
#include <gtest/gtest.h>
#include <random>

using namespace fiberCore;

namespace
{
    //- General linear flow u = u0 + L x
    class RandomLinearFlow
    :
        public LinearFlow
    {
        Matrix3 L_;
        Vector3 u0_;
    public:
        RandomLinearFlow(const Matrix3& L, const Vector3& u0, double eta)
        :
            LinearFlow(eta), L_(L), u0_(u0)
        {}
        Matrix3 gradU(double) const override { return L_; }
        Vector3 u0(double) const override { return u0_; }
    };

    //- Random bent chain of N segments (lengths around 4 d), d = 1e-5 m
    FiberSet randomChain(int N, std::mt19937& rng)
    {
        std::uniform_real_distribution<double> U(-1, 1);
        std::vector<Vector3> dirs(N);
        std::vector<double> ls(N);
        Vector3 p(1, 0, 0);
        for (int i = 0; i < N; ++i)
        {
            p = (p + 0.4*Vector3(U(rng), U(rng), U(rng))).normalized();
            dirs[i] = p;
            ls[i] = 1e-5*(4 + U(rng));
        }
        FiberSet fs;
        fs.addFiber(Vector3(U(rng), U(rng), U(rng))*1e-4, dirs, ls,
            FiberMaterial{1e-5, 1e9, 1e8});
        return fs;
    }
}


TEST(ChainSystem, BlockMatchesBandedRandom)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-1, 1);
    BeadChain bead;
    SlenderBody slender;
    const HydrodynamicModel* models[] = {&bead, &slender};
    for (const HydrodynamicModel* hydro : models)
    {
        for (int N : {1, 2, 4, 5, 8, 16, 50})
        {
            for (bool implicit : {false, true})
            {
                FiberSet fs = randomChain(N, rng);
                Matrix3 L;
                for (int k = 0; k < 9; ++k) L(k/3, k%3) = U(rng);
                RandomLinearFlow flow(L, Vector3(U(rng), U(rng), U(rng)), 2.0);
                SegmentLoads loads;
                loads.reset(N);
                for (int i = 0; i < N; ++i)
                {
                    loads.add(i, 1e-5*U(rng)*fs.p[i],
                        1e-9*Vector3(U(rng), U(rng), U(rng)));
                }
                FiberStepper::Parts parts;
                parts.dtImplicit = implicit ? 1e-3 : 0;

                std::vector<Vector3> vb(N), wb(N), vl(N), wl(N);
                StepperSettings sb;
                sb.solver = ChainSolver::block;
                FiberStepper blockStep(*hydro, sb, 4);     // grows to N
                const SolveStatus s1 = blockStep.solveRates(fs, 0, flow, 0,
                    &loads, parts, vb.data(), wb.data());
                StepperSettings sl;
                sl.solver = ChainSolver::banded;
                FiberStepper bandStep(*hydro, sl, N);
                const SolveStatus s2 = bandStep.solveRates(fs, 0, flow, 0,
                    &loads, parts, vl.data(), wl.data());

                ASSERT_TRUE(s1.ok()) << s1.message();
                ASSERT_TRUE(s2.ok()) << s2.message();
                EXPECT_LT(s1.constraintResidual, 1e-10);
                EXPECT_LT(s2.constraintResidual, 1e-10);
                EXPECT_LT(s1.balanceResidual, 1e-10) << hydro->name() << N;
                EXPECT_LT(s2.balanceResidual, 1e-10) << hydro->name() << N;

                const double a = 0.5e-5;
                double scaleV = 0, scaleW = 0, dv = 0, dw = 0;
                for (int i = 0; i < N; ++i)
                {
                    scaleV = std::max(scaleV, vl[i].norm());
                    scaleW = std::max(scaleW, wl[i].norm()*a);
                    dv = std::max(dv, (vb[i] - vl[i]).norm());
                    dw = std::max(dw, (wb[i] - wl[i]).norm()*a);
                }
                const double s = std::max(scaleV, scaleW);
                EXPECT_LT(dv/s, 1e-9) << hydro->name() << " N " << N;
                EXPECT_LT(dw/s, 1e-9) << hydro->name() << " N " << N;
                // The constraint forces agree too
                for (int i = 1; i < N; ++i)
                {
                    EXPECT_LT((blockStep.system().X[i] - bandStep.system().X[i]).norm(),
                        1e-9*bandStep.system().X[i].norm() + 1e-20);
                }
            }
        }
    }
}


TEST(ChainSystem, UniformFlowTranslatesWithoutRotation)
{
    // Any shape moves with u and does not rotate (exact for both models;
    // bending is off so the bent shape is not an internal load)
    std::mt19937 rng(3);
    const Vector3 Uf(0.3, -0.2, 0.1);
    UniformFlow flow(Uf, 5.0);
    BeadChain bead;
    SlenderBody slender;
    for (const HydrodynamicModel* hydro :
        {static_cast<const HydrodynamicModel*>(&bead),
         static_cast<const HydrodynamicModel*>(&slender)})
    {
        for (ChainSolver solver : {ChainSolver::block, ChainSolver::banded})
        {
            FiberSet fs = randomChain(6, rng);
            StepperSettings set;
            set.bending.active = false;
            set.solver = solver;
            FiberStepper st(*hydro, set, 6);
            std::vector<Vector3> v(6), w(6);
            ASSERT_TRUE(st.solveRates(fs, 0, flow, 0, nullptr,
                FiberStepper::Parts(), v.data(), w.data()).ok());
            for (int i = 0; i < 6; ++i)
            {
                EXPECT_LT((v[i] - Uf).norm(), 1e-12*Uf.norm());
                EXPECT_LT(w[i].norm()*0.5e-5, 1e-12*Uf.norm());
            }
        }
    }
}


TEST(ChainSystem, RigidRotationRotatesWithOmega)
{
    // In u = Omega x (x - x0) every rigid configuration co-rotates:
    // w_i = Omega and v_i = Omega x (x_i - x0)
    std::mt19937 rng(5);
    const Vector3 Om(0.2, -0.5, 1.0);
    const Vector3 x0(1e-4, 2e-4, -1e-4);
    RigidRotationFlow flow(Om, 5.0, x0);
    BeadChain bead;
    SlenderBody slender;
    for (const HydrodynamicModel* hydro :
        {static_cast<const HydrodynamicModel*>(&bead),
         static_cast<const HydrodynamicModel*>(&slender)})
    {
        FiberSet fs = randomChain(7, rng);
        StepperSettings set;
        set.bending.active = false;
        FiberStepper st(*hydro, set, 7);
        std::vector<Vector3> v(7), w(7);
        ASSERT_TRUE(st.solveRates(fs, 0, flow, 0, nullptr,
            FiberStepper::Parts(), v.data(), w.data()).ok());
        const double vs = Om.norm()*1e-4;
        for (int i = 0; i < 7; ++i)
        {
            EXPECT_LT((w[i] - Om).norm(), 1e-11*Om.norm());
            EXPECT_LT((v[i] - Om.cross(fs.x[i] - x0)).norm(), 1e-11*vs);
        }
    }
}


TEST(ChainSystem, ExternalLoadBalancesDrag)
{
    // A force F on one segment of a chain in quiescent fluid: the total
    // hydrodynamic force equals -F (force balance summed over the chain,
    // X terms telescope); and the drag of a single bead chain segment
    // pulled along its axis is N_b 6 pi eta a v exactly (beadChain)
    BeadChain bead;
    const double eta = 3.0, d = 1e-5;
    UniformFlow still(Vector3::Zero(), eta);
    FiberSet fs;
    fs.addStraightFiber(Vector3::Zero(), Vector3(1, 0, 0), 20*d, 4,
        FiberMaterial{d, 1e9, 0});
    SegmentLoads loads;
    loads.reset(4);
    const Vector3 F(1e-9, 0, 0);
    // Axial force at the segment centre: pure translation
    loads.add(2, 0.5*fs.l[2]*fs.p[2], F);
    StepperSettings set;
    FiberStepper st(bead, set, 4);
    std::vector<Vector3> v(4), w(4);
    ASSERT_TRUE(st.solveRates(fs, 0, still, 0, &loads,
        FiberStepper::Parts(), v.data(), w.data()).ok());
    const double vExpected = F.x()/(20*6*M_PI*eta*0.5*d);
    for (int i = 0; i < 4; ++i)
    {
        EXPECT_NEAR(v[i].x()/vExpected, 1.0, 1e-12);
        EXPECT_LT(w[i].norm()*d, 1e-12*vExpected);
    }
    // Point velocity for friction: v + w x r
    fs.v.assign(v.begin(), v.end());
    fs.w.assign(w.begin(), w.end());
    EXPECT_LT((fs.pointVelocity(1, Vector3(2e-6, 0, 0)) - v[1]).norm(),
        1e-12*vExpected);
    fs.w[1] = Vector3(0, 0, 2.0);
    EXPECT_LT((fs.pointVelocity(1, Vector3(1, 0, 0))
        - (v[1] + Vector3(0, 2.0, 0))).norm(), 1e-14);
}


TEST(ChainSystem, NonFiniteInputReported)
{
    ChainSystem sys(2);
    BeadChain bead;
    for (int i = 0; i < 2; ++i)
    {
        sys.p[i] = Vector3(1, 0, 0);
        sys.l[i] = 2e-5;
        sys.R[i].Rvv = Matrix3::Identity();
        sys.R[i].Rvw = Matrix3::Zero();
        sys.R[i].Rwv = Matrix3::Zero();
        sys.R[i].Rww = Matrix3::Identity();
        sys.R[i].fF = Vector3::Zero();
        sys.R[i].fT = Vector3::Zero();
    }
    sys.R[1].fF.x() = std::nan("");
    EXPECT_EQ(sys.solve(2, 1.0, 1e-5).code, SolveCode::nonFinite);
    EXPECT_THROW(sys.solve(3, 1.0, 1e-5), std::length_error);
    // A segment with no resistance at all is singular
    sys.R[1].fF.x() = 0;
    sys.R[0].Rvv.setZero();
    sys.R[0].Rww.setZero();
    sys.R[1].Rvv.setZero();
    sys.R[1].Rww.setZero();
    for (ChainSolver s : {ChainSolver::block, ChainSolver::banded})
    {
        sys.solver = s;
        EXPECT_EQ(sys.solve(2, 1.0, 1e-5).code, SolveCode::singular);
    }
}
