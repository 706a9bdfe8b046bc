/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Full step throughput, segment-steps/s on one core: sample the flow,
    assemble the hydrodynamics and bending, solve, integrate, for 512
    fibers of N segments in simple shear (Carreau viscosity, so the
    viscosity law is in the loop). Variants: scheme x bending x solver x
    hydrodynamic model. Timings only.

\*---------------------------------------------------------------------------*/

#include "integrate/FiberStepper.H"
#include "hydrodynamics/BeadChain.H"
#include "hydrodynamics/SlenderBody.H"
#include "flow/AnalyticFlows.H"
#include <benchmark/benchmark.h>
#include <cmath>

using namespace fiberCore;

namespace
{
    void stepBench(benchmark::State& state, const HydrodynamicModel& hydro,
        TimeScheme scheme, bool implicit, ChainSolver solver)
    {
        const int N = int(state.range(0));
        const int nF = 512;
        SimpleShearFlow shear(1.0, 1.0);
        shear.setCarreau(CarreauViscosity{1.0, 0.01, 0.5, 0.5});
        FiberSet fs;
        for (int f = 0; f < nF; ++f)
        {
            const double a = 0.1*f;
            fs.addStraightFiber(Vector3(f, 0, 0),
                Vector3(std::cos(a), std::sin(a), 0.3*std::cos(3*a)),
                5.0*N, N, FiberMaterial{1.0, 1e3, 0});
        }
        StepperSettings set;
        set.scheme = scheme;
        set.bending.implicit = implicit;
        set.solver = solver;
        FiberStepper st(hydro, set, N);
        double t = 0;
        const double dt = 1e-3;
        for (auto _ : state)
        {
            const SolveStatus s = st.step(fs, shear, t, dt);
            if (!s.ok())
            {
                state.SkipWithError(s.message());
                break;
            }
            t += dt;
        }
        state.counters["segment-steps/s"] = benchmark::Counter(
            double(fs.nSegments())*state.iterations(),
            benchmark::Counter::kIsRate);
    }

    const BeadChain bead;
    const SlenderBody slender;

    void BM_beadEulerImplicitBlock(benchmark::State& s)
    { stepBench(s, bead, TimeScheme::euler, true, ChainSolver::block); }
    void BM_beadAB2ImplicitBlock(benchmark::State& s)
    { stepBench(s, bead, TimeScheme::adamsBashforth2, true, ChainSolver::block); }
    void BM_beadAB2ExplicitBlock(benchmark::State& s)
    { stepBench(s, bead, TimeScheme::adamsBashforth2, false, ChainSolver::block); }
    void BM_beadAB2ImplicitBanded(benchmark::State& s)
    { stepBench(s, bead, TimeScheme::adamsBashforth2, true, ChainSolver::banded); }
    void BM_slenderAB2ImplicitBlock(benchmark::State& s)
    { stepBench(s, slender, TimeScheme::adamsBashforth2, true, ChainSolver::block); }
    void BM_slenderEulerImplicitBlock(benchmark::State& s)
    { stepBench(s, slender, TimeScheme::euler, true, ChainSolver::block); }
}

BENCHMARK(BM_beadEulerImplicitBlock)->Arg(4)->Arg(16)->Arg(64);
BENCHMARK(BM_beadAB2ImplicitBlock)->Arg(4)->Arg(16)->Arg(64);
BENCHMARK(BM_beadAB2ExplicitBlock)->Arg(4)->Arg(16)->Arg(64);
BENCHMARK(BM_beadAB2ImplicitBanded)->Arg(4)->Arg(16)->Arg(64);
BENCHMARK(BM_slenderAB2ImplicitBlock)->Arg(4)->Arg(16)->Arg(64);
BENCHMARK(BM_slenderEulerImplicitBlock)->Arg(4)->Arg(16)->Arg(64);

BENCHMARK_MAIN();
