/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Throughput of the pair kernels (MODEL.md "Contacts"): closestPoints
    alone and pairContact (closest points, excluded volume, friction) over
    a fixed set of 4096 random close capsule pairs.

\*---------------------------------------------------------------------------*/

#include "contact/PairContact.H"
#include "geometry/ClosestPoints.H"

#include <benchmark/benchmark.h>

#include <random>

using namespace fiberCore;

namespace
{

constexpr int nPairs = 4096;

std::vector<Segment> makeSegments()
{
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<Segment> s;
    for (int k = 0; k < 2*nPairs; ++k)
    {
        s.push_back
        (
            Segment
            {
                0.3*Vector3(U(gen), U(gen), U(gen)),
                Vector3(U(gen), U(gen), U(gen)).normalized(),
                1.0,
                0.1
            }
        );
    }
    return s;
}

void closestPointsPairs(benchmark::State& state)
{
    const std::vector<Segment> s = makeSegments();
    for (auto _ : state)
    {
        double sum = 0.0;
        for (int k = 0; k < nPairs; ++k)
        {
            sum += closestPoints(s[2*k], s[2*k + 1]).G.squaredNorm();
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations()*nPairs);
}

void pairContactPairs(benchmark::State& state)
{
    const std::vector<Segment> s = makeSegments();
    ContactParameters par = ContactParameters::defaults(1.0, 1.0, 1.0);
    par.mu = 0.3;
    const Vector3 v(1, 0, 0), w(0, 0, 1), z = Vector3::Zero();
    for (auto _ : state)
    {
        Vector3 sum = Vector3::Zero();
        for (int k = 0; k < nPairs; ++k)
        {
            sum += pairContact(s[2*k], s[2*k + 1], v, w, z, z, par).force;
        }
        benchmark::DoNotOptimize(sum.data());
    }
    state.SetItemsProcessed(state.iterations()*nPairs);
}

} // End anonymous namespace

BENCHMARK(closestPointsPairs);
BENCHMARK(pairContactPairs);

BENCHMARK_MAIN();
