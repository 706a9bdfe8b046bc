/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::Segment

Description
    One rigid segment of a fiber as the contact and neighbour code sees it:
    a capsule (cylinder with hemispherical caps) of radius a whose axis runs
    from the start hinge x0 along the unit direction p for the length l
    (docs/model.md "Fibers").

Usage
    Segment s{x0, p, l, a};
    Eigen::Vector3d c = s.centre();

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_Segment_H
#define fiberCore_Segment_H

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fiberCore
{

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

struct Segment
{
    //- Start hinge position [m]
    Vector3 x0;

    //- Unit direction
    Vector3 p;

    //- Axis length [m]
    double l;

    //- Radius a = d/2 [m]
    double a;

    //- Point at arc length s along the axis
    Vector3 at(double s) const
    {
        return x0 + s*p;
    }

    //- End hinge position
    Vector3 end() const
    {
        return x0 + l*p;
    }

    //- Segment centre (the particle position in the OpenFOAM layer)
    Vector3 centre() const
    {
        return x0 + 0.5*l*p;
    }
};

} // End namespace fiberCore

#endif
