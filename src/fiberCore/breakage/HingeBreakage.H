/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::HingeBreakage

Description
    Breakage at a hinge (docs/model.md "Breakage"): the surface bending
    stress sigma = E d theta/(2 l_h) reaches sigmaU at
        theta_crit = 2 sigmaU l_h/(E d),  l_h = (l_{i-1} + l_i)/2.
    Every breakagePeriod steps each hinge with theta > theta_crit is cut:
    the fiber splits there (FiberSet::splitFiber) into fibers with new
    unique ids; geometry, global segment indices and total length are
    unchanged. A fiber with several failed hinges is cut at all of them
    (from its far end, so local hinge indices stay valid).

Usage
    breakage { model hingeStress; hingeStressCoeffs { breakagePeriod 10; } }

    \table
        Property       | Description                    | Required | Default
        breakagePeriod | steps between checks (>= 1)    | no       | 1
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_HingeBreakage_H
#define fiberCore_HingeBreakage_H

#include "state/FiberSet.H"

namespace fiberCore
{

//- Critical hinge angle 2 sigmaU l_h/(E d)
double criticalAngle(double sigmaU, double lh, double E, double d);

class HingeBreakage
{
    int period_;

public:

    explicit HingeBreakage(int breakagePeriod = 1);

    int period() const
    {
        return period_;
    }

    //- Cut every over-critical hinge; returns the number of cuts
    int breakFibers(FiberSet& fibers) const;

    //- breakFibers on steps that are multiples of the period, else 0
    int check(FiberSet& fibers, long step) const;
};

} // End namespace fiberCore

#endif
