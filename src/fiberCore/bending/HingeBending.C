/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bending/HingeBending.H"
#include <cmath>

namespace fiberCore
{

double thetaOverSin(const Vector3& pPrev, const Vector3& p, double* theta)
{
    const double s = p.cross(pPrev).norm();
    const double c = p.dot(pPrev);
    const double th = std::atan2(s, c);
    if (theta)
    {
        *theta = th;
    }
    if (th < 1e-4)
    {
        // theta/sin theta = 1 + theta^2/6 + 7 theta^4/360 + ...
        return 1 + th*th/6;
    }
    return th/std::sin(th);
}


Vector3 hingeMoment
(
    const Vector3& pPrev,
    const Vector3& p,
    double EI,
    double lh
)
{
    return (EI/lh)*thetaOverSin(pPrev, p, nullptr)*p.cross(pPrev);
}


Matrix3 bendingProjector(const Vector3& pPrev, const Vector3& p)
{
    Vector3 m = pPrev + p;
    const double n = m.norm();
    // theta -> pi has no mean direction: fall back to the previous segment
    m = n > 1e-12 ? Vector3(m/n) : pPrev;
    return Matrix3::Identity() - m*m.transpose();
}

} // End namespace fiberCore
