/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::FrictionLaw

Description
    The tangential force of a contact (fiber-fiber or fiber-wall) as a
    function of the normal force and the tangential slip velocity: the one
    place where a friction law lives. The pair and wall contacts call it
    through ContactParameters::friction; a new law is a new class.

    RegularisedCoulomb (docs/model.md "Coulomb friction"):
        f = mu F_N dv_t/sqrt(|dv_t|^2 + epsV^2)
    along the slip dv_t (the contact applies it against the slip). Smooth
    and zero at dv_t = 0, within (epsV/|dv_t|)^2/2 of Coulomb for
    |dv_t| >> epsV.

Usage
    fiberCore::RegularisedCoulomb coulomb(0.3, 1e-4);
    par.friction = &coulomb;        // (par.mu > 0 alone: the same law)

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_FrictionLaw_H
#define fiberCore_FrictionLaw_H

#include "geometry/Segment.H"

#include <cmath>

namespace fiberCore
{

class FrictionLaw
{
public:

    virtual ~FrictionLaw() = default;

    //- The friction force f along the tangential slip dvt [m/s] for the
    //  normal force magnitude fN [N]; false (f untouched): no force
    virtual bool force(double fN, const Vector3& dvt, Vector3& f) const = 0;
};


//- Regularised Coulomb friction of coefficient mu and velocity epsV
//  (false at dvt = 0 with epsV = 0)
inline bool regularisedCoulomb
(
    const double mu,
    const double epsV,
    const double fN,
    const Vector3& dvt,
    Vector3& f
)
{
    const double den = std::sqrt(dvt.squaredNorm() + epsV*epsV);
    if (den > 0.0)
    {
        f = (mu*fN/den)*dvt;
        return true;
    }
    return false;
}


class RegularisedCoulomb
:
    public FrictionLaw
{
    double mu_;
    double epsV_;

public:

    RegularisedCoulomb(double mu = 0.0, double epsV = 0.0)
    :
        mu_(mu),
        epsV_(epsV)
    {}

    double mu() const
    {
        return mu_;
    }

    double epsV() const
    {
        return epsV_;
    }

    bool force(double fN, const Vector3& dvt, Vector3& f) const override
    {
        return regularisedCoulomb(mu_, epsV_, fN, dvt, f);
    }
};

} // End namespace fiberCore

#endif
