/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::contactModels::excludedVolume

Description
    Excluded-volume repulsion between segments (MODEL.md "Contacts",
    docs/core-contact.md): F(h) = Aev [exp(-Bev h) - exp(-Bev hc)] for the
    gap ratio h = |G|/a - 2 < hc (h = |G|/a - 1 against a wall), zero
    beyond; finite at full overlap. Overlap under a load F:
    delta = (a/Bev) ln(F/Aev) (+ the shift correction).
    The defaults are the core's ContactParameters::defaults with the matrix
    viscosity eta of the flow (the mean over the fibers' segment centres
    at the start of the first run, kept with lRef across restarts), or
    eta = rho nu if a kinematic viscosity nu is given here (material rho;
    the cloud warns when it lies outside the range of the flow's eta on
    the fibers), and the REFERENCE shear rate shearRateRef of the case
    (wall speed/gap, mean velocity/half-width; never the local rate, which
    is 0 in plug flow and would switch contacts off). lRef is the largest
    segment length of the cloud at the start of the run (kept in
    uniform/lagrangian/<cloud>/fiberCloudState across restarts).
    Neighbours: fiberCore::VerletList with cut-off (2 + hc) a and the skin
    (default auto: the cost rule at each build, docs/core-contact.md
    section 10); rebuilt when a segment end moved by skin/2, after a
    breakage and at
    the first step after each write time (so that a restart sums the
    contact forces in the same order as an uninterrupted run).

Usage
    \verbatim
    contact
    {
        model       excludedVolume;
        excludedVolumeCoeffs
        {
            // nu           1e-3;   // default: the flow's viscosity
            shearRateRef    10;     // reference shear rate [1/s]
            // Aev  1e-9;  Bev 10;  cutoff 0.69;  skin 5e-6;  nExcluded 1;
            // skin auto;  skinCostRatio 11;  // the cost rule (default)
            // treatment implicit;  // default explicit (docs/core-contact.md)
        }
    }
    \endverbatim

    \table
        Property     | Description                           | Required | Default
        nu           | kinematic viscosity of the law [m^2/s] | no | the flow's
        shearRateRef | reference shear rate [1/s]            | yes |
        Aev          | force scale [N]                       | no  | eta shearRateRef L^2 (L: longest fiber at the first start)
        treatment    | explicit or implicit (docs/core-contact.md section 9) | no  | explicit
        Bev          | steepness [-]                         | no  | 10
        cutoff       | cut-off gap ratio hc = (|G| - 2a)/a   | no  | ln(1e3)/Bev
        skin         | Verlet skin [m], or auto: at each build the minimum of the cost model for the cut-off c, the segment length and the largest end displacement per step (long segments: sqrt(2 beta c Delta)), within 0.1 a .. 2 c (docs/core-contact.md section 10) | no  | auto
        skinCostRatio | beta of skin auto: a build's cost over one step's pass over a list of range c (measured 11 in the 16 % shear cell) | no | 11
        nExcluded    | same-fiber index distance skipped     | no  | 1, or 2 when l < (2 + hc) a
    \endtable

SourceFiles
    excludedVolume.C

\*---------------------------------------------------------------------------*/

#ifndef contactModels_excludedVolume_H
#define contactModels_excludedVolume_H

#include "contactModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{

/*---------------------------------------------------------------------------*\
                          Class excludedVolume Declaration
\*---------------------------------------------------------------------------*/

class excludedVolume
:
    public contactModel
{
    //- Matrix density [kg/m^3], reference nu [m^2/s], shear rate [1/s]
    const scalar rho_;
    const scalar nu_;
    const scalar shearRateRef_;

    //- Aev [N] (-1: default), Bev, cut-off gap ratio
    const scalar Aev_;
    const scalar Bev_;
    const scalar hCut_;

    //- Skin [m] (0: auto, the cost rule, the default), the rule's cost
    //  ratio, and exclusion (0: automatic)
    const scalar skin_;
    const scalar skinCostRatio_;
    const label nExcluded_;

    //- Implicit or explicit (default) treatment
    const bool implicit_;


    //- The treatment keyword (FatalIOError for another word)
    static bool readTreatment(const dictionary& d);

    //- The skin keyword: a length, or the word auto (returns 0)
    static scalar readSkin(const dictionary& d);


public:

    //- Runtime type information
    TypeName("excludedVolume");


    //- Construct from the "contact" dictionary
    excludedVolume(const dictionary& dict, const scalar rho);

    void start
    (
        const scalar lRef,
        const scalar etaRef,
        frictionModel& friction
    ) override;

    scalar etaGiven() const override
    {
        return rho_*nu_;
    }

    //- The core's excluded-volume loads with friction
    label addLoads
    (
        const std::vector<fiberCore::Segment>& segments,
        const std::vector<fiberCore::Vector3>& v,
        const std::vector<fiberCore::Vector3>& w,
        const std::vector<fiberCore::NeighbourPair>& pairs,
        fiberCore::SegmentLoads& loads
    ) const override;

    scalar shearRateRef() const override
    {
        return shearRateRef_;
    }

    scalar skin(const scalar a) const override
    {
        // (auto: the first build's skin, before any rate is known)
        return skin_ > 0 ? skin_ : 0.5*a;
    }

    label nExcluded() const override
    {
        return nExcluded_;
    }

    bool skinAuto() const override
    {
        return skin_ == 0;
    }

    scalar skinCostRatio() const override
    {
        return skinCostRatio_;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactModels
} // End namespace Foam

#endif

// ************************************************************************* //
