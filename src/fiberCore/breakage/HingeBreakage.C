/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "breakage/HingeBreakage.H"
#include <cmath>
#include <limits>
#include <map>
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


std::size_t findCuts
(
    const std::vector<long>& idsBefore,
    const std::vector<int>& segOffsetBefore,
    const FiberSet& after,
    std::vector<HingeCut>& cuts
)
{
    if
    (
        segOffsetBefore.size() != idsBefore.size() + 1
     || segOffsetBefore.back() != after.nSegments()
    )
    {
        throw std::invalid_argument
        (
            "findCuts: the fibers before and after differ in segments"
        );
    }
    const std::size_t n0 = cuts.size();
    int piece = 0;
    for (std::size_t j = 0; j < idsBefore.size(); ++j)
    {
        const int s0 = segOffsetBefore[j];
        const int s1 = segOffsetBefore[j + 1];
        if (piece >= after.nFibers() || after.segBegin(piece) != s0)
        {
            throw std::invalid_argument
            (
                "findCuts: a fiber after does not start where one before did"
            );
        }
        // The pieces of fiber j: after's fibers starting in [s0, s1)
        for (++piece; piece < after.nFibers() && after.segBegin(piece) < s1; ++piece)
        {
            const int k = after.segBegin(piece);
            HingeCut c;
            c.parentId = idsBefore[j];
            c.childIds[0] = after.id[piece - 1];
            c.childIds[1] = after.id[piece];
            c.hinge = k - s0;
            c.theta = std::atan2
            (
                after.p[k - 1].cross(after.p[k]).norm(),
                after.p[k - 1].dot(after.p[k])
            );
            c.thetaCrit = std::numeric_limits<double>::quiet_NaN();
            c.x = after.x[after.hingeBegin(piece)];
            cuts.push_back(c);
        }
    }
    if (piece != after.nFibers())
    {
        throw std::invalid_argument("findCuts: more fibers after than cut");
    }
    return cuts.size() - n0;
}


int HingeBreakage::breakFibers
(
    FiberSet& fibers,
    std::vector<HingeCut>* records
) const
{
    // For the records: the fibers before, theta_crit per cut (by the
    // global index of the segment after the cut: unchanged by splits)
    std::vector<long> idsBefore;
    std::vector<int> offsetsBefore;
    std::map<int, double> crit;
    if (records)
    {
        idsBefore = fibers.id;
        offsetsBefore = fibers.segOffset;
    }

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
            const double thetaCrit = criticalAngle(m.sigmaU, lh, m.E, m.d);
            if (fibers.hingeAngle(f, h) > thetaCrit)
            {
                fibers.splitFiber(f, h);
                ++cuts;
                if (records)
                {
                    crit[k] = thetaCrit;
                }
            }
        }
    }

    if (records && cuts)
    {
        // (findCuts appends in the order of the fibers before)
        const std::size_t n0 = records->size();
        findCuts(idsBefore, offsetsBefore, fibers, *records);
        std::size_t j = 0;
        for (std::size_t i = n0; i < records->size(); ++i)
        {
            HingeCut& c = (*records)[i];
            while (idsBefore[j] != c.parentId)
            {
                ++j;
            }
            c.thetaCrit = crit.at(offsetsBefore[j] + c.hinge);
        }
    }
    return cuts;
}


int HingeBreakage::check
(
    FiberSet& fibers,
    long step,
    std::vector<HingeCut>* cuts
) const
{
    return step % period_ == 0 ? breakFibers(fibers, cuts) : 0;
}

} // End namespace fiberCore
