/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::ExcludedVolume

Description
    The repulsive excluded-volume force magnitude (docs/model.md
    "Contacts"), shifted to zero at the cut-off so that it has no jump:

        F(h) = A_ev [exp(-B_ev h) - exp(-B_ev hCut)]   for h < hCut
        F(h) = 0                                       for h >= hCut

    with the gap ratio h = (|G| - a_A - a_B)/a: h = |G|/a - 2 for two fibers,
    h = |G|/a - 1 against a wall face or a wall edge (radius 0). F is finite
    for every h >= -2 (full overlap, |G| = 0: A_ev (e^{2 B_ev} - ...)).

    Overlap under a load F (the steady state of a constant push F against
    the repulsion): delta = -a h = (a/B_ev) ln(F/A_ev + exp(-B_ev hCut)),
    i.e. the unshifted law's (a/B_ev) ln(F/A_ev) corrected for the shift.

    Defaults (docs/core-contact.md derives them):
        A_ev = eta gdotRef l^2  (Schmid et al. scale; reference shear rate,
                                 never the local one)
        B_ev = 10               (decay length a/10)
        hCut = ln(1e3)/B_ev     (force dropped to 1e-3 A_ev; 0.69 for B = 10)

Usage
    ExcludedVolume ev = ExcludedVolume::defaults(eta, gdotRef, l);
    double F = ev.force(G.norm()/a - 2.0);

    \table
        Property | Description                          | Required | Default
        Aev      | force scale [N]                      | no  | eta gdotRef l^2
        Bev      | steepness [-]                        | no  | 10
        hCut     | cut-off gap ratio (|G|/a - 2) [-]    | no  | ln(1e3)/Bev
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_ExcludedVolume_H
#define fiberCore_ExcludedVolume_H

namespace fiberCore
{

struct ExcludedVolume
{
    //- Force scale A_ev [N]
    double Aev;

    //- Steepness B_ev [-]
    double Bev;

    //- Cut-off gap ratio hCut [-]: no force for h >= hCut
    double hCut;

    //- Shifted force magnitude at gap ratio h (>= 0; finite for h >= -2)
    double force(double h) const;

    //- Stiffness -dF/d|G| = (B_ev/a) A_ev exp(-B_ev h) [N/m] at gap ratio h
    //  (0 beyond the cut-off)
    double stiffness(double h, double a) const;

    //- Implicit contacts: the larger of the tangent stiffness at h and the
    //  secant stiffness over a predicted approach dh >= 0 (in units of a):
    //  (F(h - dh) - F(h))/(a dh). The law is convex, so the secant is the
    //  larger: a pair closing fast meets the force it will reach
    double responseStiffness(double h, double dh, double a) const;

    //- Overlap delta = -a h at which the force equals F (F >= 0)
    double overlapUnderLoad(double F, double a) const;

    //- Axis-axis cut-off distance for two capsules of radii aA, aB, with
    //  the gap ratio measured in units of a
    double cutoffDistance(double aA, double aB, double a) const
    {
        return aA + aB + hCut*a;
    }

    //- The documented defaults from the viscosity eta [Pa s], a reference
    //  shear rate gdotRef [1/s] (e.g. wall velocity/gap, flow rate/area^1.5)
    //  and the length L [m] the loads scale with: the FIBER length (the
    //  flow presses fibers together over their whole length,
    //  docs/core-contact.md "Defaults")
    static ExcludedVolume defaults(double eta, double gdotRef, double l);
};

} // End namespace fiberCore

#endif
