/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "contact/ExcludedVolume.H"

#include <algorithm>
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


double fiberCore::ExcludedVolume::stiffness(double h, double a) const
{
    if (!(h < hCut))
    {
        return 0.0;
    }
    return Aev*Bev*std::exp(-Bev*h)/a;
}


double fiberCore::ExcludedVolume::responseStiffness
(
    double h,
    double dh,
    double a
) const
{
    const double kt = stiffness(h, a);
    if (!(dh > 1e-12) || !(h - dh < hCut))
    {
        return kt;
    }
    // (h - dh >= -2: the force is finite down to full overlap)
    const double h1 = std::max(h - dh, -2.0);
    const double ks = (force(h1) - force(h))/(a*(h - h1));
    return std::max(kt, ks);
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
