/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The flow at every segment centre of every fiber of the cloud's chains,
    at time t, one fiber at a time: visit(f, x, s) gets fiber f's centres x
    and samples s. For the start-up checks (the guard's references and
    limits, the contact law's viscosity), not the step: the step samples
    the hydrodynamic model's own points.

\*---------------------------------------------------------------------------*/

#ifndef fiberCentreSamples_H
#define fiberCentreSamples_H

#include "fiberChainMap.H"
#include "flowProviderModel.H"
#include <vector>

namespace Foam
{

template<class Visit>
void forEachFiberCentreSamples
(
    fiberChainMap& map,
    const flowProviderModel& flow,
    const scalar t,
    Visit visit
)
{
    const fiberCore::FiberSet& all = map.fibers();
    std::vector<fiberCore::Vector3> x;
    std::vector<fiberCore::FlowSample> s;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        const int N = all.nSegments(f);
        const int k0 = all.segBegin(f);
        const int h0 = all.hingeBegin(f);
        x.resize(N);
        s.resize(N);
        for (int i = 0; i < N; ++i)
        {
            x[i] = all.x[h0 + i] + 0.5*all.l[k0 + i]*all.p[k0 + i];
        }
        flow.setFiber(map.cells(f), &all.x[h0], &all.p[k0], &all.l[k0]);
        flow.sample(x.data(), N, t, s.data());
        visit(f, x, s);
    }
}

} // End namespace Foam

#endif

// ************************************************************************* //
