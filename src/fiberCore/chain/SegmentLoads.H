/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::SegmentLoads

Description
    External loads on segments, indexed by global segment index: the sum of
    the contact (excluded-volume, friction, wall) forces F^c_ik on each
    segment and their moment about the segment's start hinge x_i,
    sum_k r_ik x F^c_ik (docs/model.md "Unknowns and balance equations").
    Contact models add into it; the chain solve reads it.

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_SegmentLoads_H
#define fiberCore_SegmentLoads_H

#include "geometry/Segment.H"
#include <vector>

namespace fiberCore
{

struct SegmentLoads
{
    //- Force on each segment [N]
    std::vector<Vector3> force;

    //- Moment of those forces about the segment's start hinge [N m]
    std::vector<Vector3> torque;

    //- Size for n segments, all zero
    void reset(std::size_t n)
    {
        force.assign(n, Vector3::Zero());
        torque.assign(n, Vector3::Zero());
    }

    //- Add force f acting at arm r from the start hinge of segment k
    void add(std::size_t k, const Vector3& r, const Vector3& f)
    {
        force[k] += f;
        torque[k] += r.cross(f);
    }
};

} // End namespace fiberCore

#endif
