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
    - dumpFindPairs, dumpContactStep (only with FIBERFOAM_BENCH_DUMP set to
      a file of the FIBERFOAM_NEIGHBOUR_DUMP test hook, e.g. a step of
      benchmarks/cases/denseShear): the same two on a real state, with the
      dump's box, cut-off, skin and nExcluded; the step is the implicit one
      (coulomb mu 0.5 and the response, as in the shear cell), over the
      whole Verlet list, at rest (v = w = 0)

\*---------------------------------------------------------------------------*/

#include "contact/PairContact.H"
#include "neighbour/CellList.H"
#include "neighbour/VerletList.H"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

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

struct Dump
{
    std::vector<Segment> segments;
    std::vector<SegmentId> ids;
    PeriodicBox box;
    double cutoff = 0.0;
    double skin = 0.0;
    int nExcluded = 1;
};

//- The segments of a FIBERFOAM_NEIGHBOUR_DUMP file (radius from the cut-off
//  of the default law: cutoff = (2 + hCut) a)
bool readDump(Dump& d, ContactParameters& par)
{
    const char* name = std::getenv("FIBERFOAM_BENCH_DUMP");
    if (!name || !*name)
    {
        return false;
    }
    std::ifstream is(name);
    std::string line, word;
    std::getline(is, line);
    {
        std::istringstream ls(line);
        while (ls >> word)
        {
            if (word == "skin") ls >> d.skin;
            else if (word == "cutoff") ls >> d.cutoff;
            else if (word == "nExcluded") ls >> d.nExcluded;
        }
    }
    std::getline(is, line);
    {
        std::istringstream ls(line);
        ls >> word >> word;
        for (int k = 0; k < 3; ++k)
        {
            int p = 0;
            ls >> p >> d.box.length[k];
            d.box.periodic[k] = p != 0;
            if (k < 2) ls.ignore(1);
        }
    }
    std::getline(is, line);
    int n = 0;
    {
        std::istringstream ls(line);
        ls >> word >> word >> n;
    }
    par = ContactParameters::defaults(1.0, 1.0, 1.0);
    const double a = d.cutoff/(2.0 + par.ev.hCut);
    par.mu = 0.5;
    par.epsV = 1e-3*a;
    par.implicit = true;
    par.dt = 0.02;
    for (int k = 0; k < n; ++k)
    {
        SegmentId id;
        Vector3 x0, x1;
        is >> id.fiber >> id.index >> x0[0] >> x0[1] >> x0[2] >> x1[0] >> x1[1]
            >> x1[2];
        const double len = (x1 - x0).norm();
        d.segments.push_back(Segment{x0, (x1 - x0)/len, len, a});
        d.ids.push_back(id);
    }
    return is.good() && n > 0 && d.cutoff > 0.0 && d.skin > 0.0;
}

void dumpFindPairs(benchmark::State& state)
{
    Dump d;
    ContactParameters par;
    if (!readDump(d, par))
    {
        state.SkipWithError("FIBERFOAM_BENCH_DUMP: no readable dump file");
        return;
    }
    CellList cells(d.cutoff + d.skin, d.box, d.nExcluded);
    std::vector<NeighbourPair> pairs;
    for (auto _ : state)
    {
        cells.findPairs(d.segments, d.ids, pairs);
        benchmark::DoNotOptimize(pairs.data());
    }
    const double N = static_cast<double>(d.segments.size());
    state.counters["segments"] = N;
    state.counters["cells"] = cells.nCells()[0]*cells.nCells()[1]*cells.nCells()[2];
    state.counters["pairs_per_segment"] = pairs.size()/N;
    state.counters["narrow_per_segment"] = cells.nNarrow()/N;
    state.counters["ns_per_segment"] = benchmark::Counter
    (
        N*1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert
    );
}

void dumpContactStep(benchmark::State& state)
{
    Dump d;
    ContactParameters par;
    if (!readDump(d, par))
    {
        state.SkipWithError("FIBERFOAM_BENCH_DUMP: no readable dump file");
        return;
    }
    VerletList list(d.cutoff, d.skin, d.box, d.nExcluded);
    list.update(d.segments, d.ids);
    const std::vector<Vector3> zero(d.segments.size(), Vector3::Zero());
    SegmentLoads loads;
    int nActive = 0;
    for (auto _ : state)
    {
        list.update(d.segments, d.ids);
        loads.reset(d.segments.size());
        loads.resetResponse(d.segments.size());
        nActive = addContactLoads(d.segments, zero, zero, list.pairs(), par, loads);
        benchmark::DoNotOptimize(loads.force.data());
    }
    const double N = static_cast<double>(d.segments.size());
    state.counters["listed_per_segment"] = list.pairs().size()/N;
    state.counters["contacts_per_segment"] = nActive/N;
    state.counters["ns_per_segment"] = benchmark::Counter
    (
        N*1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert
    );
}

} // End anonymous namespace

BENCHMARK(dumpFindPairs)->Unit(benchmark::kMillisecond);
BENCHMARK(dumpContactStep)->Unit(benchmark::kMillisecond);

BENCHMARK(cellListFindPairs)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);
BENCHMARK(contactStep)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
