/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Scaling of the neighbour search and contact loads with the number of
    segments N (MODEL.md "Neighbour search"): random bent fibers of 10
    segments (l = 1, a = 0.1, aspect ratio 50) at a fixed volume fraction of
    5 % in a periodic cube, so the density is the same for every N. O(N)
    shows as a constant time per segment (counter ns_per_segment).
    - cellListFindPairs: a full cell-list search (range = cutoff + skin),
      i.e. one Verlet rebuild
    - contactStep: the per-step work between rebuilds: narrow phase over
      the Verlet list and excluded-volume + friction loads

\*---------------------------------------------------------------------------*/

#include "contact/PairContact.H"
#include "neighbour/CellList.H"
#include "neighbour/VerletList.H"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

using namespace fiberCore;

namespace
{

constexpr double l = 1.0;
constexpr double a = 0.1;
constexpr double phi = 0.05;
constexpr int segmentsPerFiber = 10;
constexpr double skin = 0.5*a;

struct Setup
{
    std::vector<Segment> segments;
    std::vector<SegmentId> ids;
    std::vector<Vector3> v;
    std::vector<Vector3> w;
    PeriodicBox box;
    ContactParameters par;
    double cutoff;
};

Setup makeSetup(int N)
{
    Setup s;
    s.par = ContactParameters::defaults(1.0, 1.0, l);
    s.par.mu = 0.3;
    s.cutoff = s.par.ev.cutoffDistance(a, a, a);
    const double segVolume = M_PI*a*a*l + 4.0/3.0*M_PI*a*a*a;
    const double L = std::cbrt(N*segVolume/phi);
    s.box.length = Vector3(L, L, L);
    s.box.periodic = {{true, true, true}};

    std::mt19937 gen(42);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::normal_distribution<double> G(0.0, 1.0);
    const int nFibers = N/segmentsPerFiber;
    for (int f = 0; f < nFibers; ++f)
    {
        Vector3 x(U(gen)*L, U(gen)*L, U(gen)*L);
        Vector3 p = Vector3(G(gen), G(gen), G(gen)).normalized();
        for (int k = 0; k < segmentsPerFiber; ++k)
        {
            s.segments.push_back(Segment{x, p, l, a});
            s.ids.push_back(SegmentId{f, k});
            s.v.push_back(Vector3(G(gen), G(gen), G(gen)));
            s.w.push_back(Vector3(G(gen), G(gen), G(gen)));
            x += l*p;
            const Vector3 ax = p.cross(Vector3(G(gen), G(gen), G(gen))).normalized();
            p = (Eigen::AngleAxisd(0.3*U(gen), ax)*p).normalized();
        }
    }
    return s;
}

void cellListFindPairs(benchmark::State& state)
{
    const Setup s = makeSetup(static_cast<int>(state.range(0)));
    CellList cells(s.cutoff + skin, s.box, 1);
    std::vector<NeighbourPair> pairs;
    for (auto _ : state)
    {
        cells.findPairs(s.segments, s.ids, pairs);
        benchmark::DoNotOptimize(pairs.data());
    }
    const double N = static_cast<double>(s.segments.size());
    state.SetItemsProcessed(state.iterations()*static_cast<long>(N));
    state.counters["pairs_per_segment"] = pairs.size()/N;
    state.counters["narrow_per_segment"] = cells.nNarrow()/N;
    state.counters["ns_per_segment"] = benchmark::Counter
    (
        N*1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert
    );
}

void contactStep(benchmark::State& state)
{
    const Setup s = makeSetup(static_cast<int>(state.range(0)));
    VerletList list(s.cutoff, skin, s.box, 1);
    list.update(s.segments, s.ids);
    std::vector<NeighbourPair> contacts;
    SegmentLoads loads;
    int nActive = 0;
    for (auto _ : state)
    {
        list.update(s.segments, s.ids);
        list.contactPairs(s.segments, contacts);
        loads.reset(s.segments.size());
        nActive = addContactLoads(s.segments, s.v, s.w, contacts, s.par, loads);
        benchmark::DoNotOptimize(loads.force.data());
    }
    const double N = static_cast<double>(s.segments.size());
    state.SetItemsProcessed(state.iterations()*static_cast<long>(N));
    state.counters["contacts_per_segment"] = nActive/N;
    state.counters["ns_per_segment"] = benchmark::Counter
    (
        N*1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert
    );
}

} // End anonymous namespace

BENCHMARK(cellListFindPairs)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);
BENCHMARK(contactStep)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
