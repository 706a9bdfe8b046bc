/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bending/HingeLaw.H"
#include "bending/HingeBending.H"

namespace fiberCore
{

double LinearHinge::stiffness
(
    const FiberMaterial& m,
    double lPrev,
    double l,
    const Vector3& pPrev,
    const Vector3& p
) const
{
    const double EI = m.E*m.areaMoment();
    return EI/(0.5*(lPrev + l))*thetaOverSin(pPrev, p, nullptr);
}


const LinearHinge& LinearHinge::instance()
{
    static const LinearHinge law;
    return law;
}

} // End namespace fiberCore
