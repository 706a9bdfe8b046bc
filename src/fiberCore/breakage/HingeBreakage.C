/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "breakage/HingeBreakage.H"
#include <stdexcept>

namespace fiberCore
{

double criticalAngle(double sigmaU, double lh, double E, double d)
{
    return 2*sigmaU*lh/(E*d);
}


HingeBreakage::HingeBreakage(int breakagePeriod)
:
    period_(breakagePeriod)
{
    if (breakagePeriod < 1)
    {
        throw std::invalid_argument("HingeBreakage: breakagePeriod < 1");
    }
}


int HingeBreakage::breakFibers(FiberSet& fibers) const
{
    int cuts = 0;
    // Backwards over fibers: a split inserts fiber f+1, leaving lower
    // indices (still to be visited) unchanged
    for (int f = fibers.nFibers() - 1; f >= 0; --f)
    {
        // A copy: splitFiber inserts into fibers.material (a reference
        // would dangle after the first cut of this fiber)
        const FiberMaterial m = fibers.material[f];
        for (int h = fibers.nSegments(f) - 1; h >= 1; --h)
        {
            const int k = fibers.segBegin(f) + h;
            const double lh = 0.5*(fibers.l[k - 1] + fibers.l[k]);
            if (fibers.hingeAngle(f, h) > criticalAngle(m.sigmaU, lh, m.E, m.d))
            {
                fibers.splitFiber(f, h);
                ++cuts;
            }
        }
    }
    return cuts;
}


int HingeBreakage::check(FiberSet& fibers, long step) const
{
    return step % period_ == 0 ? breakFibers(fibers) : 0;
}

} // End namespace fiberCore
