/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::SlenderBody

Description
    Local anisotropic slender-body resistance (docs/model.md
    "slenderBody"), calibrated to Jeffery-Cox. Per unit length at arc
    length s of segment i (r = s p):
        f = -(zetaPar p p + zetaPerp (I - p p)) (v + w x r - u(r))
        zetaPerp = 4 pi eta/(ln(2 rp) + 1/2),
        zetaPar  = 2 pi eta/(ln(2 rp) - 1/2),
    rp = L/d the fiber's contour aspect ratio (clamped to >= 2), plus a
    rotational resistance per unit length
        t = betaPrime (Omega - w),  betaPrime = zetaPerp L^2/(6 (re^2 - 1)),
    re = 1.24 rp/sqrt(ln rp) (Cox). Integrated with nGauss Gauss-Legendre
    points per segment (2: exact for a linear flow and uniform eta).

    Calibration (derivation in docs/core-chain.md): for a rigid straight
    rod the local drag alone gives a torque K (p x D p + Omega_perp - w_perp)
    about its centre, K = zetaPerp L^3/12, which by itself gives lambda = 1.
    Adding B (Omega - w) gives pdot = W p + lambda (D p - (p.D p) p) with
    lambda = K/(K + B). Jeffery-Cox lambda = (re^2 - 1)/(re^2 + 1) needs
    B = 2 K/(re^2 - 1) = zetaPerp L^3/(6 (re^2 - 1)). Distributed per unit
    length (betaPrime above) a segment of length l_i gets
    beta_i = zetaPerp l_i L^2/(6 (re^2 - 1)): the rotational term scales as
    l_i L^2, i.e. as n^2 l^3 for n equal segments, so that a straight stiff
    chain of any segment count has the same total B and the same lambda as
    one segment.

Usage
    hydrodynamics { model slenderBody; slenderBodyCoeffs { nGauss 2; } }

    \table
        Property | Description                   | Required | Default
        model    | slenderBody                   | yes      |
        nGauss   | Gauss points per segment 1..4 | no       | 2
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_SlenderBody_H
#define fiberCore_SlenderBody_H

#include "hydrodynamics/HydrodynamicModel.H"

namespace fiberCore
{

class SlenderBody
:
    public HydrodynamicModel
{
    int nGauss_;

public:

    explicit SlenderBody(int nGauss = 2);

    const char* name() const override
    {
        return "slenderBody";
    }

    //- Cox's effective aspect ratio 1.24 rp/sqrt(ln rp), rp clamped >= 2
    static double coxRe(double rp);

    //- Jeffery shape factor (re^2 - 1)/(re^2 + 1) the model reproduces
    static double lambda(double rp);

    void layout
    (
        const double* l,
        int N,
        double d,
        SampleLayout& out
    ) const override;

    void resistance
    (
        const Vector3& p,
        double l,
        double L,
        double d,
        const double* s,
        const double* weight,
        int n,
        const FlowSample* flow,
        SegmentResistance& R
    ) const override;
};

} // End namespace fiberCore

#endif
