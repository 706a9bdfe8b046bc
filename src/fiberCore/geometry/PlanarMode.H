/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::PlanarMode

Description
    The 2-D planar mode (docs/model.md "2-D planar mode"): the fibers lie in
    a plane of unit normal n and move in it. Off (n = 0, the default) it
    does nothing: no arithmetic of the 3-D path changes.

    What is restricted, and where:
      - the chain solve (ChainSystem::solve, StepperSettings::planar):
        every force is projected into the plane, F - (F.n) n, and every
        moment onto the normal, (M.n) n (M x n = 0); then the solved rates:
        v in the plane, w along n. For directions p in the plane this keeps
        the hinge constraint v_{i+1} = v_i + w_i x l_i p_i exact (the
        reason is given at the projection in ChainSystem.C);
      - the contact normal (ContactParameters::planar, pairContact): the
        in-plane part of the closest-point vector, and where that vanishes
        (coplanar axes that cross, or axes crossing in projection) the
        in-plane normal of one axis that pushes the segment that went
        through back (inPlaneNormal);
      - the directions where the cloud gathers its chains (fiberChainMap):
        projected into the plane (only if they have an out-of-plane part).

    The OpenFOAM layer switches it on for a mesh with empty patches (one
    cell thick): n is the empty direction of mesh.solutionD(), a coordinate
    axis, for which both projections are exact (a component set to zero):
    a direction in the plane stays in it bit for bit. The code projects
    with keepInPlane and keepAlongNormal, which leave a vector that is
    already there untouched: a problem that is planar anyway gives the
    same bits as in 3-D mode.

Usage
    StepperSettings set;  set.planar = PlanarMode(Vector3(0, 0, 1));
    ContactParameters par; par.planar = set.planar;

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_PlanarMode_H
#define fiberCore_PlanarMode_H

#include "geometry/Segment.H"

namespace fiberCore
{

struct PlanarMode
{
    //- Unit normal of the plane; zero: off (3-D)
    Vector3 n = Vector3::Zero();

    PlanarMode() = default;

    //- On with the normal of the plane (normalised; zero: off)
    explicit PlanarMode(const Vector3& normal)
    :
        n(normal.squaredNorm() > 0 ? Vector3(normal.normalized())
          : Vector3::Zero())
    {}

    bool on() const
    {
        return n.squaredNorm() > 0;
    }

    //- The part of a vector in the plane: u - (u.n) n
    Vector3 inPlane(const Vector3& u) const
    {
        return u - u.dot(n)*n;
    }

    //- The part of a vector along the normal: (u.n) n
    Vector3 alongNormal(const Vector3& u) const
    {
        return u.dot(n)*n;
    }

    //- Project u into the plane where it has a normal part (a vector in
    //  the plane is left as it is, bit for bit: no signed zero changes)
    void keepInPlane(Vector3& u) const
    {
        if (u.dot(n) != 0)
        {
            u = inPlane(u);
        }
    }

    //- Project u onto the normal where it has an in-plane part (likewise)
    void keepAlongNormal(Vector3& u) const
    {
        if (inPlane(u).squaredNorm() != 0)
        {
            u = alongNormal(u);
        }
    }
};

} // End namespace fiberCore

#endif
