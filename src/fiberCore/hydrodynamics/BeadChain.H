/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::BeadChain

Description
    The dissertation's hydrodynamics (docs/model.md "beadChain"): each
    segment is a row of touching beads of radius a = d/2; bead j feels
    Stokes drag F = 6 pi eta a (u - v - w x r_j) and torque
    T = 8 pi eta a^3 (Omega - w) with the local eta, u, Omega at its centre.

    Non-integer l/d (an open choice): the beads are laid out per FIBER, not
    per segment: N_b = max(1, round(L/d)) beads at arc lengths
    S_k = (k - 1/2) L/N_b along the contour, each belonging to the segment
    that contains it. A bead on a hinge (within 1e-9 of the spacing) is
    shared: weight 1/2 at the end of the earlier segment and 1/2 at the
    start of the later one, so that the layout is mirror-symmetric (the
    reversed chain has the mirrored layout; before, such a bead went to the
    later segment, and a straight fiber of 16 segments at l/d 2.5 tilted
    its chord in compression). The drag and torque of a bead scale with
    its weight.
    For integer l_i/d this is the dissertation's s_j = (j - 1/2) d per
    segment; for any segmentation of a straight fiber the beads are evenly
    spaced, so a rigid straight chain follows Jeffery exactly with
    lambda = (N_b^2 - 1)/(N_b^2 + 3) whatever the segment count. A segment
    shorter than the spacing that receives no bead gets one at its centre
    (else its spin would be free and the chain system singular).

Usage
    hydrodynamics { model beadChain; }

    \table
        Property | Description        | Required | Default
        model    | beadChain          | yes      |
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_BeadChain_H
#define fiberCore_BeadChain_H

#include "hydrodynamics/HydrodynamicModel.H"

namespace fiberCore
{

class BeadChain
:
    public HydrodynamicModel
{
public:

    const char* name() const override
    {
        return "beadChain";
    }

    //- Bead count of a fiber of contour length L, diameter d
    static int nBeads(double L, double d);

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
