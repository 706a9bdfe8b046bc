/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "contact/ExcludedVolume.H"

#include <cmath>

double fiberCore::ExcludedVolume::force(double h) const
{
    if (!(h < hCut))
    {
        return 0.0;
    }
    // Shift: subtract the value at hCut, so F -> 0 continuously there
    return Aev*(std::exp(-Bev*h) - std::exp(-Bev*hCut));
}


double fiberCore::ExcludedVolume::overlapUnderLoad(double F, double a) const
{
    // Invert F = Aev (exp(-B h) - exp(-B hc)) for h, delta = -a h
    return (a/Bev)*std::log(F/Aev + std::exp(-Bev*hCut));
}


fiberCore::ExcludedVolume fiberCore::ExcludedVolume::defaults
(
    double eta,
    double gdotRef,
    double l
)
{
    ExcludedVolume ev;
    ev.Aev = eta*gdotRef*l*l;
    ev.Bev = 10.0;
    ev.hCut = std::log(1e3)/ev.Bev;
    return ev;
}
