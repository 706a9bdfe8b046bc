/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberStepGuard

Description
    A run is either right or stopped with a message: the explicit limits
    of the time step, checked at start-up (and again when deltaT changes),
    cheap checks on every fiber after every step, and the invariants of the
    cloud at every write. The limits are derived in docs/model.md
    "Stability limits"; each stop names the fiber, the time, the criterion
    and a remedy, and comes before anything of the step is written.

    Start-up, with the integrator's stability radius r (Euler 2, AB2 1):
      - explicit bending (linearHinge, implicit false): dt < r/Lambda_max,
        Lambda_max the fastest bending decay rate of the discrete chain
        (fiberCore::bendingMaxRate) for each fiber's N, shortest segment,
        d, E and the smallest eta sampled on it;
      - explicit contact stiffness (docs/core-contact.md section 9,
        contact treatment explicit only): a stop beyond the isolated
        contact's shearRateRef l_max dt < r a/B_ev, a warning beyond the
        dense-suspension rule shearRateRef dt < r 3 l_max a/(4 B_ev L_max^2);
      - contact displacement per step (docs/model.md "Displacement per
        step"): (gdot L_max/sqrt(3)) dt < h_c a + delta_b, gdot the larger
        of the sampled shear rate and shearRateRef, delta_b the overlap
        bound below; the smaller of the two contact limits is applied.
    Every step, per fiber (from the flow samples of its solve):
      - finite velocities and flow samples at every sample point (a NaN
        fails every comparison, so it is tested first);
      - |v_q - u_q| <= velocityFactor (U_ref + gdot_ref L) at every sample
        point q (v_q = v + w x (s_q p)), U_ref and gdot_ref the largest
        |u| and shear rate sampled so far (a difference, not a ratio to
        |u|, which vanishes at walls and stagnation points). Legitimate
        motion stays within U_ref + 0.9 gdot_ref L (docs/model.md
        "Velocity bound for a per-step guard", which recommends 2), but
        explicit wall contacts overshoot it in transients, measured: 3.2
        |u| on the first touch at the contact limit (tests/cases/wallStop),
        4.3 |u| in a concave corner of curved wall patches at a seventh of
        it (tests/cases/wallPatches, step). Hence the default factor 10,
        more than twice the largest transient seen; the blow-ups the guard
        is for are beyond 1e3 (issue 9: 3e5 m/s in a flow of 10 m/s);
      - a segment centre moves less than jumpFraction L relative to the
        flow in one step (advection itself is exact at any step);
      - the largest normal force of the step's pair contacts stays within
        F_b = 10 (3 pi/2) max(eta_max gdot L_max^2, Aev), the
        overlap within delta(F_b) (docs/model.md "Overlap bound for a
        per-step guard": fibers seeded crossing, a contact too stiff for
        the step).
    At every write (the particles):
      - finite positions and fields, unit directions (|p| - 1 < 1e-9);
      - in the 2-D planar mode, directions in the plane (|p.n| <= 1e-12:
        the planar mode keeps them there exactly, docs/model.md);
      - closed chains: consecutive segments of a fiber meet to within
        1e-8 l, directly or across a cyclic pair (tracking places each
        centre within 1e-9 l of its target; parked segments, status >= 2,
        are skipped);
      - the total length is conserved, except what left through outlets.

Usage
    In constant/<cloud>Properties, all optional:
    \verbatim
    guard
    {
        stop            true;   // false: warn only (experts)
        velocityFactor  10;     // docs/model.md "Velocity bound"
        jumpFraction    0.5;    // of the fiber's contour length
    }
    \endverbatim

SourceFiles
    fiberStepGuard.C

\*---------------------------------------------------------------------------*/

#ifndef fiberStepGuard_H
#define fiberStepGuard_H

#include "dictionary.H"
#include "integrate/FiberStepper.H"
#include "periodicShifts.H"
#include "geometry/PlanarMode.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;
class fiberSegment;
class fiberChainMap;
class flowProviderModel;
class bendingModel;
class contactModel;

/*---------------------------------------------------------------------------*\
                        Class fiberStepGuard Declaration
\*---------------------------------------------------------------------------*/

class fiberStepGuard
{
    // Private data

        const word cloudName_;

        //- Stop on a violation (false: warn)
        const bool stop_;

        //- k of the velocity bound
        const scalar velocityFactor_;

        //- Largest centre jump per step, fraction of L
        const scalar jumpFraction_;

        //- Largest |u| [m/s], shear rate [1/s] and viscosity [Pa s]
        //  sampled so far
        scalar Uref_;
        scalar gdotRef_;
        scalar etaMax_;

        //- The overlap bound: the largest normal contact force [N] and the
        //  overlap it reaches [m] (0: no contact law)
        scalar forceBound_;
        scalar overlapBound_;

        //- The explicit limits [s] (GREAT: none) and what set them
        scalar dtBending_;
        scalar dtContact_;

        //- The dense-suspension contact rule (a warning only)
        scalar dtDense_;
        string bendingWhy_;
        string contactWhy_;

        //- Bending on: the fastest hinge relaxation rate [1/s] of the
        //  stiffest fiber (0: none) and which fiber; implicit or explicit
        scalar hingeRate_;
        scalar hingeLength_;
        string hingeWhy_;
        bool implicitBending_;

        //- The deltaT last checked against them
        scalar dtChecked_;

        //- Violations warned about (stop false)
        mutable label nWarnings_;

        //- The largest implicit hinge rate over the shear rate
        static const scalar hingeRateRatioMax;


    // Private Member Functions

        //- Implicit bending: the stiffest fiber's hinge rate
        void hingeStiffness
        (
            const fiberCore::FiberSet& all,
            const fiberCore::HydrodynamicModel& hydro,
            const std::vector<scalar>& key,
            const std::vector<scalar>& etaMin
        );

        //- The start-up log line: references and limits
        void logLimits() const;

        //- Stop if the hinges are too stiff to resolve in double precision
        void checkHingeStiffness() const;

        //- Stop or warn
        void violation(const string& what) const;

        //- The largest |u|, shear rate and the smallest eta of a fiber's
        //  samples (shear rate: sqrt(2 D:D) with gradU, else 2 |Omega|,
        //  and the differences of u along the fiber)
        void scan
        (
            const std::vector<fiberCore::FlowSample>& s,
            const std::vector<fiberCore::Vector3>& x,
            scalar& Umax,
            scalar& gdotMax,
            scalar& etaMin
        );

        //- U_ref and gdot_ref grow with the first sample of each of a
        //  fiber's N segments
        void growReferences
        (
            const std::vector<fiberCore::FlowSample>& s,
            const fiberCore::SampleLayout& lay,
            const int N
        );

        //- The explicit bending limit of fiber f with viscosity eta
        scalar bendingLimit
        (
            const fiberCore::FiberSet& fibers,
            const int f,
            const fiberCore::HydrodynamicModel& hydro,
            const scalar eta,
            const scalar radius
        ) const;


        //- The documented contact rule's limit (contact model active)
        void contactLimit
        (
            const fiberCore::FiberSet& fibers,
            const contactModel& contact,
            const scalar radius
        );

        //- One particle at a write: finite, a unit direction, in the plane
        //  of a 2-D mesh
        void checkSegment
        (
            const fiberCloud& cloud,
            const fiberSegment& s,
            const fiberCore::PlanarMode& planar
        ) const;

        //- Consecutive segments of each fiber meet (sorts segs into chains)
        void checkChains
        (
            const fiberCloud& cloud,
            std::vector<const fiberSegment*>& segs,
            const UList<periodicTransform>& shifts
        ) const;

        //- The overlap bound (docs/model.md "Overlap bound for a per-step
        //  guard"), after the
        //  flow was sampled
        void overlapLimit
        (
            const fiberCore::FiberSet& fibers,
            const contactModel& contact
        );


public:

    // Constructors

        //- Construct from the cloud's properties (optional sub-dict guard)
        fiberStepGuard(const dictionary& cloudDict, const word& cloudName);


    // Member Functions

        //- Sample the flow on every fiber at t, compute the explicit
        //  limits and check deltaT against them
        void start
        (
            fiberChainMap& map,
            const flowProviderModel& flow,
            const fiberCore::HydrodynamicModel& hydro,
            const fiberCore::TimeIntegrator& integrator,
            const bendingModel& bending,
            const contactModel& contact,
            const scalar t,
            const scalar dt
        );

        //- The allowance for elastic recoil of fiber f [m/s]
        scalar elasticSpeed
        (
            const fiberCore::FiberSet& all,
            const int f,
            const scalar L
        ) const;

        //- Check deltaT against the limits (again when it changed)
        void checkTimeStep(const scalar dt);

        //- The smallest explicit limit [s] (GREAT: none)
        scalar explicitLimit() const
        {
            return min(dtBending_, dtContact_);
        }

        //- The sampled shear rate reference [1/s]
        scalar shearRateRef() const
        {
            return gdotRef_;
        }

        //- The load of the overlap bound [N] (0: no contact law)
        scalar forceBound() const
        {
            return forceBound_;
        }

        //- After the contact loads of the step from t0: the deepest
        //  contact against the overlap bound
        void checkOverlap
        (
            const fiberCore::FiberSet& fibers,
            const contactModel& contact,
            const scalar t0
        ) const;

        //- After fiber f's step from t0 by dt with the stepper
        void checkFiber
        (
            const fiberCore::FiberSet& fibers,
            const int f,
            const fiberCore::FiberStepper& stepper,
            const scalar t0,
            const scalar dt
        );

        //- The invariants of the cloud (a write): lengthOut is the length
        //  that left through outlets since lengthStart was taken
        void checkInvariants
        (
            const fiberCloud& cloud,
            const UList<periodicTransform>& shifts,
            const fiberCore::PlanarMode& planar,
            const scalar lengthStart,
            const scalar lengthOut
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
