/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberTimeStepControl

Description
    Adaptive time stepping of fiberFoam (issue 12, section 5;
    docs/model.md "Adaptive time stepping"): with "adjustTimeStep yes;" in
    system/controlDict, after every step the cloud measures
        - the largest local rate of the flow on the fibers' sample points,
          max(2 |Omega|, sqrt(2 D:D)), times the step: the strain per step,
          the accuracy limit of the orbits (AB2 at gdot dt 0.01: 3.4e-4 rad
          per Jeffery period, docs/tradeStudy.md);
        - the largest change of a segment's direction [rad],
        - the largest change of a hinge angle [rad],
        - with contacts: the largest displacement of a segment centre, as
          a fraction of its diameter, and the largest contact load as a
          fraction of the guard's overlap-bound load,
    and the next deltaT is the step scaled so that the largest of them
    reaches its limit, with OpenFOAM's damping (setDeltaT.H: at most
    1 + 0.1 f and 1.2 times the step, f = limit/measured), at most half the
    guard's explicit limits and controlDict's maxDeltaT. The measures cost
    nothing when adjustTimeStep is off.

    constant/fiberCloudProperties (all optional; the defaults):
        adjustTimeStepCoeffs
        {
            maxStrain            0.01;   // local flow rate x deltaT
            maxRotation          0.005;  // [rad] per step
            maxHingeAngleChange  0.005;  // [rad] per step
            maxDisplacement      0.1;    // per step, fraction of d (contacts)
            maxContactLoad       0.5;    // fraction of the guard's bound
        }
    maxRotation 0.005 rad is a rigid fiber's turn per step at gdot dt 0.01
    (gdot/2 at 45 degrees). The rotation alone is no accuracy measure of an
    orbit: a nearly aligned fiber turns slowly, and its phase error there
    comes back re^2 times larger at the flip (measured: maxRotation 0.005
    alone, 1278 steps per period, error 0.19 rad against 3.4e-4 at fixed
    gdot dt 0.01); hence maxStrain. So the step adapts to where the flow is
    fast (a gate against its runner) and to bending and contact events.

SourceFiles
    fiberTimeStepControl.C

\*---------------------------------------------------------------------------*/

#ifndef fiberTimeStepControl_H
#define fiberTimeStepControl_H

#include "dictionary.H"
#include "state/FiberSet.H"
#include "flow/FlowField.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberTimeStepControl
{
    // Private data

        bool active_;
        bool contacts_;
        const scalar maxStrain_;
        const scalar maxRotation_;
        const scalar maxHingeChange_;
        const scalar maxDisplacement_;
        const scalar maxContactLoad_;

        //- Largest measures of the current step (rate: the flow's [1/s])
        scalar rate_;
        scalar rotation_;
        scalar hingeChange_;
        scalar displacement_;
        scalar contactLoad_;

        //- A fiber's directions, hinge angles and segment centres before
        //  its step
        std::vector<fiberCore::Vector3> pOld_;
        std::vector<fiberCore::Vector3> cOld_;
        std::vector<double> thetaOld_;

        //- The hinge angles after each fiber's step, by segment index
        //  (the hinge before the segment), with the directions they were
        //  computed from and a stamp per afterFiber call: the next step's
        //  old angles where the directions are still the same to the bit
        //  (no second atan2 per hinge per step)
        std::vector<fiberCore::Vector3> pCache_;
        std::vector<double> thetaCache_;
        std::vector<unsigned long long> stamp_;
        unsigned long long nStamps_;


    // Private Member Functions

        //- Whether the cache holds the angles of fiber f's current
        //  directions (segments k0 to k0 + N - 1)
        bool cached(const fiberCore::FiberSet& all, int k0, int N) const;


public:

    // Constructors

        //- From the cloud's dictionary (fiberCloudProperties)
        explicit fiberTimeStepControl(const dictionary& cloudDict);


    // Member Functions

        //- The solver turns it on (controlDict adjustTimeStep yes); with
        //  contacts the displacement and contact-load limits apply too
        void activate(const bool contacts)
        {
            active_ = true;
            contacts_ = contacts;
        }

        bool active() const
        {
            return active_;
        }

        //- Around fiber f's step
        void beforeFiber(const fiberCore::FiberSet& all, const int f);
        void afterFiber(const fiberCore::FiberSet& all, const int f);

        //- The flow samples of the fiber's step (the stepper's)
        void flowRate(const std::vector<fiberCore::FlowSample>& s);

        //- The step's largest contact load fN against the guard's bound
        void contactLoad(const scalar fN, const scalar bound);

        //- The next deltaT after a step dt, at most dtMax; resets the
        //  measures
        scalar nextDeltaT(const scalar dt, const scalar dtMax);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
