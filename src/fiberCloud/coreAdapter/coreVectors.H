/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The one conversion between OpenFOAM's vector and the core's Vector3
    (Eigen). Component by component: no arithmetic, so a value that crosses
    the boundary comes back bit for bit.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_coreVectors_H
#define fiberFoam_coreVectors_H

#include "vector.H"
#include "geometry/Segment.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- OpenFOAM vector to the core's Vector3
inline fiberCore::Vector3 toEigen(const vector& v)
{
    return fiberCore::Vector3(v.x(), v.y(), v.z());
}

//- The core's Vector3 to an OpenFOAM vector
inline vector toFoam(const fiberCore::Vector3& v)
{
    return vector(v.x(), v.y(), v.z());
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
