/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    fiberCore::rotate: rotate a vector by the rotation vector phi (angle
    |phi| about phi/|phi|) with Rodrigues' formula
        p' = p cos(phi) + (k x p) sin(phi) + k (k.p)(1 - cos(phi)),
    1 - cos written as 2 sin^2(phi/2) (no cancellation), so |p'| = |p| to
    round-off (docs/model.md "Time integration").

Usage
    p = rotate(p, w*dt);

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_Rotation_H
#define fiberCore_Rotation_H

#include "geometry/Segment.H"
#include <cmath>

namespace fiberCore
{

//- p rotated by the rotation vector phi
inline Vector3 rotate(const Vector3& p, const Vector3& phi)
{
    const double ang = phi.norm();
    if (ang == 0)
    {
        return p;
    }
    const Vector3 k = phi/ang;
    const double sh = std::sin(0.5*ang);
    return p*std::cos(ang) + k.cross(p)*std::sin(ang)
        + k*(k.dot(p))*(2*sh*sh);
}

} // End namespace fiberCore

#endif
