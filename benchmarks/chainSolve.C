/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Per-fiber chain-system solve time (assembled resistances, scaling,
    solve, residual check), O(N) block elimination vs LAPACK dgbsv, for
    N = 1 .. 64 segments, explicit and implicit bending. Timings only.

\*---------------------------------------------------------------------------*/

#include "chain/ChainSystem.H"
#include "integrate/FiberStepper.H"
#include "hydrodynamics/BeadChain.H"
#include "flow/AnalyticFlows.H"
#include <benchmark/benchmark.h>
#include <cmath>

using namespace fiberCore;

namespace
{
    void prepare(ChainSystem& sys, int N, bool implicit)
    {
        // A bent bead chain in shear: take the stepper's assembly once
        BeadChain hydro;
        SimpleShearFlow shear(1.0, 1.0);
        std::vector<Vector3> dirs(N);
        for (int i = 0; i < N; ++i)
        {
            dirs[i] = Vector3(1, 0.3*std::sin(i), 0.2*std::cos(i));
        }
        FiberSet fs;
        fs.addFiber(Vector3::Zero(), dirs, std::vector<double>(N, 5.0),
            FiberMaterial{1.0, 1e6, 0});
        StepperSettings set;
        FiberStepper st(hydro, set, N);
        std::vector<Vector3> v(N), w(N);
        FiberStepper::Parts parts;
        parts.dtImplicit = implicit ? 0.01 : 0;
        st.solveRates(fs, 0, shear, 0, nullptr, parts, v.data(), w.data());
        const ChainSystem& s = st.system();
        for (int i = 0; i < N; ++i)
        {
            sys.p[i] = s.p[i]; sys.l[i] = s.l[i]; sys.R[i] = s.R[i];
            sys.Fc[i] = s.Fc[i]; sys.Tc[i] = s.Tc[i]; sys.M[i] = s.M[i];
            sys.c[i] = s.c[i];
        }
    }

    void solveBench(benchmark::State& state, ChainSolver solver, bool implicit)
    {
        const int N = int(state.range(0));
        ChainSystem sys(N, solver);
        prepare(sys, N, implicit);
        double res = 0;
        for (auto _ : state)
        {
            const SolveStatus st = sys.solve(N, 1.0, 0.5);
            res = std::max(res, st.constraintResidual);
            benchmark::DoNotOptimize(sys.v.data());
        }
        state.counters["segments/s"] = benchmark::Counter(
            double(N)*state.iterations(), benchmark::Counter::kIsRate);
        state.counters["residual"] = res;
    }

    void BM_blockExplicit(benchmark::State& s) { solveBench(s, ChainSolver::block, false); }
    void BM_bandedExplicit(benchmark::State& s) { solveBench(s, ChainSolver::banded, false); }
    void BM_blockImplicit(benchmark::State& s) { solveBench(s, ChainSolver::block, true); }
    void BM_bandedImplicit(benchmark::State& s) { solveBench(s, ChainSolver::banded, true); }
}

BENCHMARK(BM_blockExplicit)->RangeMultiplier(2)->Range(1, 64);
BENCHMARK(BM_bandedExplicit)->RangeMultiplier(2)->Range(1, 64);
BENCHMARK(BM_blockImplicit)->RangeMultiplier(2)->Range(1, 64);
BENCHMARK(BM_bandedImplicit)->RangeMultiplier(2)->Range(1, 64);

BENCHMARK_MAIN();
