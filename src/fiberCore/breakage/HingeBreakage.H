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

    Cut records (HingeCut, for the breakage event log): the fiber's id
    before the check, the ids of the two pieces on either side of the cut
    after all of the check's cuts, the hinge index in that fiber, theta,
    theta_crit and the hinge position. findCuts derives them for any law
    that cuts with FiberSet::splitFiber (which keeps the global segment
    order), from the ids and segment offsets before the check; theta is
    the hinge angle of the unchanged directions, bit for bit the value the
    law compared.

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

#include <vector>

namespace fiberCore
{

//- One cut of a breakage check
struct HingeCut
{
    //- Id of the cut fiber before the check
    long parentId = -1;

    //- Ids of the pieces before and after the cut (after all the check's
    //  cuts: ids that exist in the fiber set)
    long childIds[2] = {-1, -1};

    //- Hinge index in the parent fiber (1..N-1)
    int hinge = 0;

    //- Hinge angle at the cut [rad]
    double theta = 0;

    //- The law's critical angle [rad] (NaN: the law did not report one)
    double thetaCrit = 0;

    //- Hinge position [m]
    Vector3 x = Vector3::Zero();
};


//- Append to cuts one record per cut that turned the fibers (idsBefore,
//  segOffsetBefore) into after (pieces by FiberSet::splitFiber: same
//  global segment order), thetaCrit NaN. Returns the number appended
std::size_t findCuts
(
    const std::vector<long>& idsBefore,
    const std::vector<int>& segOffsetBefore,
    const FiberSet& after,
    std::vector<HingeCut>& cuts
);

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

    //- Cut every over-critical hinge; returns the number of cuts. With
    //  cuts: one record per cut appended (theta_crit included)
    int breakFibers
    (
        FiberSet& fibers,
        std::vector<HingeCut>* cuts = nullptr
    ) const;

    //- breakFibers on steps that are multiples of the period, else 0
    int check
    (
        FiberSet& fibers,
        long step,
        std::vector<HingeCut>* cuts = nullptr
    ) const;
};

} // End namespace fiberCore

#endif
