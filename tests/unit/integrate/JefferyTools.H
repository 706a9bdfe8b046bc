/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Helpers for the Jeffery-orbit unit tests (MODEL.md "Jeffery orbits"):
    non-dimensional units eta = 1, gdot = 1, d = 1; simple shear
    u = (y, 0, 0).

\*---------------------------------------------------------------------------*/

#ifndef fiberCoreTest_JefferyTools_H
#define fiberCoreTest_JefferyTools_H

#include "integrate/FiberStepper.H"
#include "flow/AnalyticFlows.H"
#include <cmath>
#include <vector>

namespace fiberCoreTest
{

using namespace fiberCore;

//- Beadchain period T gdot = sqrt(2) pi (N^2+3)/sqrt(N^2+1)
inline double beadPeriod(int Nb)
{
    const double n2 = double(Nb)*Nb;
    return std::sqrt(2.0)*M_PI*(n2 + 3)/std::sqrt(n2 + 1);
}

//- Jeffery period 2 pi (re + 1/re)
inline double jefferyPeriod(double re)
{
    return 2*M_PI*(re + 1/re);
}

//- Orbit constant C = tan(th) sqrt(re^2 sin^2 ph + cos^2 ph)/re
inline double orbitConstant(const Vector3& p, double re)
{
    const double th = std::atan2(std::hypot(p.x(), p.y()), p.z());
    const double ph = std::atan2(p.y(), p.x());
    const double s = std::sin(ph), c = std::cos(ph);
    return std::tan(th)*std::sqrt(re*re*s*s + c*c)/re;
}

//- Result of a period measurement
struct PeriodRun
{
    double period = 0;
    double maxResidual = 0;
    double maxHingeAngle = 0;
    bool ok = true;
};

//- Straight fiber of aspect ratio rp in nSeg segments, starting along x
//  in simple shear; T from the first two sign changes of p_x of the first
//  segment (T/2 apart), crossing times linearly interpolated
inline PeriodRun measurePeriod
(
    const HydrodynamicModel& hydro,
    double rp,
    int nSeg,
    double dt,
    double E,
    double tMax,
    TimeScheme scheme = TimeScheme::adamsBashforth2
)
{
    SimpleShearFlow shear(1.0, 1.0);
    StepperSettings set;
    set.scheme = scheme;
    set.bending.active = nSeg > 1;
    set.bending.implicit = true;
    FiberSet fs;
    fs.addStraightFiber(Vector3::Zero(), Vector3(1, 0, 0), rp, nSeg,
        FiberMaterial{1.0, E, 0});
    FiberStepper stepper(hydro, set, nSeg);

    PeriodRun run;
    std::vector<double> cross;
    double t = 0;
    // Start slightly rotated so that p_x changes sign cleanly
    double pxOld = fs.p[0].x();
    while (t < tMax && cross.size() < 2)
    {
        const SolveStatus st = stepper.step(fs, shear, t, dt);
        run.ok = run.ok && st.ok();
        run.maxResidual = std::max(run.maxResidual,
            stepper.maxConstraintResidual());
        t += dt;
        for (int h = 1; h < nSeg; ++h)
        {
            run.maxHingeAngle = std::max(run.maxHingeAngle, fs.hingeAngle(0, h));
        }
        const double px = fs.p[0].x();
        if ((px < 0) != (pxOld < 0))
        {
            cross.push_back(t - dt*px/(px - pxOld));
        }
        pxOld = px;
    }
    run.period = cross.size() == 2 ? 2*(cross[1] - cross[0]) : -1;
    return run;
}

} // End namespace fiberCoreTest

#endif
