/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::HingeLaw

Description
    The spring of one hinge: the coefficient k_h such that the moment
    segment i-1 exerts on segment i is k_h (p_i x p_{i-1}), and the implicit
    bending linearisation uses c_i = dt k_h (see HingeBending.H). The chain
    stepper asks the law once per hinge and step; a new bending law (a
    nonlinear or plastic hinge) is a new class.

    LinearHinge (docs/model.md "Bending"): k_h = (E I/l_h) theta/sin theta,
    l_h = (l_{i-1} + l_i)/2, so that |M_i| = E I theta/l_h.

Usage
    StepperSettings s;
    s.bending.law = &myLaw;          // null: LinearHinge

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_HingeLaw_H
#define fiberCore_HingeLaw_H

#include "state/FiberSet.H"

namespace fiberCore
{

class HingeLaw
{
public:

    virtual ~HingeLaw() = default;

    //- k_h [N m] of the hinge between segments of lengths lPrev and l and
    //  directions pPrev and p, of a fiber of material m
    virtual double stiffness
    (
        const FiberMaterial& m,
        double lPrev,
        double l,
        const Vector3& pPrev,
        const Vector3& p
    ) const = 0;
};


class LinearHinge
:
    public HingeLaw
{
public:

    double stiffness
    (
        const FiberMaterial& m,
        double lPrev,
        double l,
        const Vector3& pPrev,
        const Vector3& p
    ) const override;

    //- The one instance the stepper uses when no law is given
    static const LinearHinge& instance();
};

} // End namespace fiberCore

#endif
