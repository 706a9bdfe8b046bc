/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::HydrodynamicModel

Description
    Abstract hydrodynamic resistance of the segments of one chain
    (docs/model.md "Hydrodynamics"). A model
      1. lays out flow sample points along each segment (arc length s from
         the segment's start hinge, and a weight), and
      2. from the FlowSamples there returns the segment's linear
         resistance, moments about the start hinge x_i:
             F = fF - Rvv v - Rvw w
             T = fT - Rwv v - Rww w
         with v the start-hinge velocity and w the angular velocity.
    The chain system (chain/ChainSystem.H) assembles these. Everything is
    in SI units with dynamic viscosity eta.

    Implementations: BeadChain ("beadChain"), SlenderBody ("slenderBody").

Usage
    BeadChain model;
    model.layout(lengths, N, d, layout);
    // sample flow at x_i + s p_i, then
    model.resistance(p, l, L, d, s, wgt, n, samples, R);

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_HydrodynamicModel_H
#define fiberCore_HydrodynamicModel_H

#include "flow/FlowField.H"
#include <vector>

namespace fiberCore
{

//- Linear hydrodynamic resistance of one segment (moments about x_i)
struct SegmentResistance
{
    Matrix3 Rvv;
    Matrix3 Rvw;
    Matrix3 Rwv;
    Matrix3 Rww;

    //- Force and moment of the flow on the segment at rest [N], [N m]
    Vector3 fF;
    Vector3 fT;
};


//- Sample points of one chain: for segment i the entries
//  begin[i] .. begin[i+1]-1 of s (arc length from x_i) and weight
struct SampleLayout
{
    std::vector<double> s;
    std::vector<double> weight;
    std::vector<int> begin;

    int nSamples() const
    {
        return int(s.size());
    }
};


class HydrodynamicModel
{
public:

    virtual ~HydrodynamicModel() = default;

    //- Keyword of the model
    virtual const char* name() const = 0;

    //- Sample points of a chain of N segments of lengths l, diameter d
    virtual void layout
    (
        const double* l,
        int N,
        double d,
        SampleLayout& out
    ) const = 0;

    //- Resistance of one segment (direction p, length l) of a fiber of
    //  contour length L and diameter d, from its n samples (s, weight, flow)
    virtual void resistance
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
    ) const = 0;
};


//- Skew matrix [r]_x with [r]_x y = r x y
inline Matrix3 skew(const Vector3& r)
{
    Matrix3 S;
    S <<      0, -r.z(),  r.y(),
          r.z(),      0, -r.x(),
         -r.y(),  r.x(),      0;
    return S;
}

} // End namespace fiberCore

#endif
