/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberStepGuard.H"
#include "fiberCloud.H"
#include "fiberChainMap.H"
#include "fiberChainOrder.H"
#include "fiberCentreSamples.H"
#include "coreVectors.H"
#include "flowProviderModel.H"
#include "bendingModel.H"
#include "contactModel.H"
#include "MinMax.H"
#include "integrate/BendingStability.H"
#include "integrate/TimeIntegrator.H"
#include <map>
#include <tuple>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

const Foam::scalar Foam::fiberStepGuard::hingeRateRatioMax = 1e10;


Foam::fiberStepGuard::fiberStepGuard
(
    const dictionary& cloudDict,
    const word& cloudName
)
:
    cloudName_(cloudName),
    stop_(cloudDict.subOrEmptyDict("guard").getOrDefault<bool>("stop", true)),
    velocityFactor_
    (
        cloudDict.subOrEmptyDict("guard").getCheckOrDefault<scalar>
        (
            "velocityFactor", 10, scalarMinMax(1, GREAT)
        )
    ),
    jumpFraction_
    (
        cloudDict.subOrEmptyDict("guard").getCheckOrDefault<scalar>
        (
            "jumpFraction", 0.5, scalarMinMax(VSMALL, GREAT)
        )
    ),
    Uref_(0),
    gdotRef_(0),
    etaMax_(0),
    forceBound_(0),
    overlapBound_(0),
    dtBending_(GREAT),
    dtContact_(GREAT),
    dtDense_(GREAT),
    hingeRate_(0),
    hingeLength_(0),
    implicitBending_(false),
    dtChecked_(-1),
    nWarnings_(0)
{
    if (!stop_)
    {
        WarningInFunction
            << "Cloud " << cloudName_ << ": guard { stop false; }: the"
            << " stability checks only warn; a run past them may be"
            << " silently wrong" << endl;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberStepGuard::violation(const string& what) const
{
    if (stop_)
    {
        FatalErrorInFunction
            << "Cloud " << cloudName_ << ": " << what.c_str() << nl
            << "    (the stability guard, docs/model.md \"Stability"
            << " limits\"; nothing of this step is written. Experts can"
            << " turn the stop into a warning: guard { stop false; })"
            << exit(FatalError);
    }
    // At most 10 warnings, then every 1000th
    const label n = nWarnings_++;
    if (n < 10 || n % 1000 == 0)
    {
        WarningInFunction
            << "Cloud " << cloudName_ << " (" << n + 1 << "): "
            << what.c_str() << endl;
    }
}


void Foam::fiberStepGuard::scan
(
    const std::vector<fiberCore::FlowSample>& s,
    const std::vector<fiberCore::Vector3>& x,
    scalar& Umax,
    scalar& gdotMax,
    scalar& etaMin
)
{
    for (size_t q = 0; q < x.size(); ++q)
    {
        Umax = max(Umax, s[q].u.norm());
        etaMin = min(etaMin, s[q].eta);
        etaMax_ = max(etaMax_, s[q].eta);
        scalar gdot = 2*s[q].Omega.norm();
        if (s[q].hasGradU)
        {
            const fiberCore::Matrix3 D =
                0.5*(s[q].gradU + s[q].gradU.transpose());
            gdot = max(gdot, std::sqrt(2*D.squaredNorm()));
        }
        if (q > 0)
        {
            const scalar dx = (x[q] - x[q - 1]).norm();
            if (dx > 0)
            {
                gdot = max(gdot, (s[q].u - s[q - 1].u).norm()/dx);
            }
        }
        gdotMax = max(gdotMax, gdot);
    }
}


Foam::scalar Foam::fiberStepGuard::bendingLimit
(
    const fiberCore::FiberSet& all,
    const int f,
    const fiberCore::HydrodynamicModel& hydro,
    const scalar eta,
    const scalar radius
) const
{
    // The chain of N segments of the fiber's shortest length: its fastest
    // mode is at least as fast as the fiber's
    scalar lMin = GREAT;
    for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
    {
        lMin = min(lMin, all.l[k]);
    }
    const fiberCore::FiberMaterial& m = all.material[f];
    const scalar rate = fiberCore::bendingMaxRate
    (
        hydro, all.nSegments(f), lMin, m.d, m.E, eta
    );
    return rate > 0 ? radius/rate : GREAT;
}


void Foam::fiberStepGuard::contactLimit
(
    const fiberCore::FiberSet& all,
    const contactModel& contact,
    const scalar radius
)
{
    if (!contact.active() || !all.nSegments() || contact.parameters().implicit)
    {
        // (implicit contacts: the stiffness sets no limit; the displacement
        // per step, overlapLimit, still applies)
        return;
    }

    // The documented rule (docs/core-contact.md "Time-step rule"): the
    // flow presses fibers together with F ~ 2 pi eta gdot L^2 (the fiber
    // length: measured up to 1.2-5.5 eta gdot L^2 at 16 %), the stiffness
    // there is Bev F/a, a segment's drag 3 pi eta l; the pair's relative
    // mode is stable for dt 2 k/zeta < r:
    // shearRateRef dt < r 3 l a/(4 Bev L^2)
    scalar lMax = 0;
    scalar aMax = 0;
    scalar Lmax = 0;
    for (const double l : all.l)
    {
        lMax = max(lMax, l);
    }
    for (int f = 0; f < all.nFibers(); ++f)
    {
        aMax = max(aMax, 0.5*all.material[f].d);
        Lmax = max(Lmax, scalar(all.contourLength(f)));
    }
    const scalar Bev = contact.parameters().ev.Bev;
    // A stop beyond the isolated contact's limit (a pair pressed by one
    // segment's drag: shearRateRef l dt < r a/Bev, the rule before issue
    // 11), which no explicit contact survives; a warning beyond the dense
    // rule, which is 3-5x conservative at 16 % and more in dilute clouds
    dtContact_ = radius*aMax/(Bev*lMax*contact.shearRateRef());
    dtDense_ = radius*3*lMax*aMax/(4*Bev*sqr(Lmax)*contact.shearRateRef());
    contactWhy_ = "explicit contact stiffness: shearRateRef "
      + Foam::name(contact.shearRateRef()) + " 1/s, Bev "
      + Foam::name(Bev) + ", largest segment " + Foam::name(lMax)
      + " m, longest fiber " + Foam::name(Lmax) + " m, radius "
      + Foam::name(aMax) + " m (isolated contact: shearRateRef l dt < "
      + Foam::name(radius) + " a/Bev; dense rule shearRateRef dt < "
      + Foam::name(radius) + " 3 l a/(4 Bev L^2) = "
      + Foam::name(dtDense_*contact.shearRateRef()) + "; contact/"
      + "excludedVolumeCoeffs/treatment implicit lifts both)";
}


void Foam::fiberStepGuard::overlapLimit
(
    const fiberCore::FiberSet& all,
    const contactModel& contact
)
{
    if (!contact.active() || !all.nSegments())
    {
        return;
    }
    // Ten times the load of a contact that holds the longest fiber still
    // in the strongest shear (beadChain: (3 pi/2) eta gdot L^2, with the
    // largest eta and shear rate sampled or the law's shearRateRef), and
    // at least ten times (3 pi/2) Aev (the default Aev = eta gdotRef L^2 is
    // that load's scale; a uniform flow has no shear); the overlap grows
    // only with the log of the load. Measured at 16 %: 1.2-5.5 eta gdot
    // L^2 (docs/core-contact.md section 9)
    scalar Lmax = 0;
    scalar aMax = 0;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        scalar L = 0;
        for (int k = all.segBegin(f); k < all.segBegin(f) + all.nSegments(f); ++k)
        {
            L += all.l[k];
        }
        Lmax = max(Lmax, L);
        aMax = max(aMax, 0.5*all.material[f].d);
    }
    const scalar c = 1.5*constant::mathematical::pi;
    const scalar gdot = max(gdotRef_, contact.shearRateRef());
    forceBound_ = 10*c*max
    (
        etaMax_*gdot*sqr(Lmax), contact.parameters().ev.Aev
    );
    overlapBound_ =
        contact.parameters().ev.overlapUnderLoad(forceBound_, aMax);

    // The displacement per step (docs/model.md "Displacement per step"):
    // no pair first seen deeper than the bound, at the approach speed
    // gdot L/sqrt(3) of the fastest fiber
    const scalar hc = contact.parameters().ev.hCut;
    const scalar dtMove =
        (hc*aMax + overlapBound_)/(gdot*Lmax/std::sqrt(3.0));
    if (dtMove < dtContact_)
    {
        dtContact_ = dtMove;
        contactWhy_ = "contact displacement per step: approach speed gdot"
            " L/sqrt(3) = " + Foam::name(gdot*Lmax/std::sqrt(3.0))
          + " m/s (shear rate " + Foam::name(gdot) + " 1/s, longest fiber "
          + Foam::name(Lmax) + " m) against the cut-off gap hc a = "
          + Foam::name(hc*aMax) + " m plus the overlap bound "
          + Foam::name(overlapBound_) + " m";
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberStepGuard::start
(
    fiberChainMap& map,
    const flowProviderModel& flow,
    const fiberCore::HydrodynamicModel& hydro,
    const fiberCore::TimeIntegrator& integrator,
    const bendingModel& bending,
    const contactModel& contact,
    const scalar t,
    const scalar dt
)
{
    const fiberCore::FiberSet& all = map.fibers();
    const scalar radius = integrator.stabilityRadius();
    const bool explicitBending = bending.active() && !bending.implicit();
    const bool implicitBending = bending.active() && bending.implicit();

    // The flow on every fiber's segment centres; the bending limit, by its
    // leading order eta l^4/(E d^4), for the fibers near the smallest
    // (within a factor 4: the corrections in d/l and ln rp are smaller)
    std::vector<scalar> etaMin(all.nFibers(), GREAT);
    std::vector<scalar> key(all.nFibers(), GREAT);
    scalar keyMin = GREAT;
    forEachFiberCentreSamples
    (
        map, flow, t,
        [&]
        (
            const int f,
            const std::vector<fiberCore::Vector3>& x,
            const std::vector<fiberCore::FlowSample>& s
        )
        {
            const int N = all.nSegments(f);
            const int k0 = all.segBegin(f);
            scan(s, x, Uref_, gdotRef_, etaMin[f]);
            if ((explicitBending || implicitBending) && N >= 2)
            {
                scalar lMin = GREAT;
                for (int k = k0; k < k0 + N; ++k)
                {
                    lMin = min(lMin, all.l[k]);
                }
                const fiberCore::FiberMaterial& m = all.material[f];
                key[f] = etaMin[f]*pow4(lMin)/(m.E*pow4(m.d));
                keyMin = min(keyMin, key[f]);
            }
        }
    );
    for (int f = 0; explicitBending && f < all.nFibers(); ++f)
    {
        if (all.nSegments(f) >= 2 && key[f] <= 4*keyMin)
        {
            const scalar dtf = bendingLimit(all, f, hydro, etaMin[f], radius);
            if (dtf < dtBending_)
            {
                const fiberCore::FiberMaterial& m = all.material[f];
                dtBending_ = dtf;
                bendingWhy_ = "explicit bending of fiber "
                  + Foam::name(label(all.id[f])) + " ("
                  + Foam::name(all.nSegments(f)) + " segments, d "
                  + Foam::name(m.d) + " m, E " + Foam::name(m.E)
                  + " Pa, smallest eta on it " + Foam::name(etaMin[f])
                  + " Pa s)";
            }
        }
    }

    implicitBending_ = implicitBending;
    if (implicitBending || explicitBending)
    {
        hingeStiffness(all, hydro, key, etaMin);
    }
    contactLimit(all, contact, radius);
    reduce(Uref_, maxOp<scalar>());
    reduce(gdotRef_, maxOp<scalar>());
    reduce(etaMax_, maxOp<scalar>());
    overlapLimit(all, contact);

    logLimits();
    checkHingeStiffness();
    checkTimeStep(dt);
}


void Foam::fiberStepGuard::logLimits() const
{
    Info<< "fiberCloud " << cloudName_ << ": guard: U_ref " << Uref_
        << " m/s, shear rate ref " << gdotRef_ << " 1/s (sampled), explicit"
        << " limits: bending "
        << (dtBending_ < GREAT ? Foam::name(dtBending_) + " s" : "none")
        << ", contact "
        << (dtContact_ < GREAT ? Foam::name(dtContact_) + " s" : "none");
    if (forceBound_ > 0)
    {
        Info<< "; overlap bound " << overlapBound_ << " m (contact force "
            << forceBound_ << " N)";
    }
    if (hingeRate_ > 0 && implicitBending_)
    {
        Info<< "; implicit bending: fastest hinge rate " << hingeRate_
            << " 1/s, " << hingeRate_/max(gdotRef_, VSMALL)
            << " times the shear rate ref (limit " << hingeRateRatioMax << ")";
    }
    Info<< nl << endl;
}


void Foam::fiberStepGuard::hingeStiffness
(
    const fiberCore::FiberSet& all,
    const fiberCore::HydrodynamicModel& hydro,
    const std::vector<scalar>& key,
    const std::vector<scalar>& etaMin
)
{
    // The fastest rate is the fiber's of smallest eta l^4/(E d^4) (leading
    // order, as for the explicit limit): the rate of that fiber only
    int fMin = -1;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        if (all.nSegments(f) >= 2 && (fMin < 0 || key[f] < key[fMin]))
        {
            fMin = f;
        }
    }
    if (fMin >= 0)
    {
        scalar lMin = GREAT;
        for (int k = all.segBegin(fMin); k < all.segBegin(fMin + 1); ++k)
        {
            lMin = min(lMin, all.l[k]);
        }
        const fiberCore::FiberMaterial& m = all.material[fMin];
        hingeRate_ = fiberCore::bendingMaxRate
        (
            hydro, all.nSegments(fMin), lMin, m.d, m.E, etaMin[fMin]
        );
        hingeLength_ = all.contourLength(fMin);
        hingeWhy_ = "fiber " + Foam::name(label(all.id[fMin])) + " ("
          + Foam::name(all.nSegments(fMin)) + " segments of " + Foam::name(lMin)
          + " m, d " + Foam::name(m.d) + " m, E " + Foam::name(m.E)
          + " Pa, smallest eta on it " + Foam::name(etaMin[fMin]) + " Pa s)";
    }
    reduce(hingeRate_, maxOp<scalar>());
}


void Foam::fiberStepGuard::checkHingeStiffness() const
{
    // Beyond about 1e10 (measured, docs/tradeStudy.md "Stability map") the
    // round-off of the implicit hinge solve, relative to the drag that sets
    // the fiber's rotation, turns the rotation wrong without any blow-up. A
    // shear rate below the round-off of the velocity (gdot L < 1e-9 U_ref:
    // a uniform flow) turns no fiber: nothing to resolve
    const bool shear = gdotRef_*hingeLength_ > 1e-9*Uref_ && gdotRef_ > 0;
    if (implicitBending_ && shear && hingeRate_ > hingeRateRatioMax*gdotRef_)
    {
        violation
        (
            "the hinges of " + hingeWhy_ + " relax at " + Foam::name(hingeRate_)
          + " 1/s, " + Foam::name(hingeRate_/gdotRef_) + " times the flow's"
          + " shear rate " + Foam::name(gdotRef_) + " 1/s (limit "
          + Foam::name(hingeRateRatioMax) + "): too stiff for the implicit"
          + " bending to resolve in double precision, and rigid for all"
          + " purposes. Use fewer, longer segments (the rate falls as"
          + " l^-4): one segment per fiber is exact for a rigid fiber"
        );
    }
}


void Foam::fiberStepGuard::checkTimeStep(const scalar dt)
{
    if (dt == dtChecked_)
    {
        return;
    }
    dtChecked_ = dt;
    if (dt > dtDense_ && dt <= dtContact_)
    {
        WarningInFunction
            << "Cloud " << cloudName_ << ": deltaT " << dt << " s exceeds the"
            << " dense-suspension contact rule " << dtDense_ << " s ("
            << contactWhy_.c_str() << "): stable only while the pair loads"
            << " stay below 2 pi eta gdot L^2 / (dt/rule); dense clouds (10 %"
            << " and more) need deltaT <= " << dtDense_ << " s or the implicit"
            << " treatment" << endl;
    }
    for (const auto& lim :
        {
            std::make_pair(dtBending_, &bendingWhy_),
            std::make_pair(dtContact_, &contactWhy_)
        })
    {
        if (dt > lim.first)
        {
            violation
            (
                "deltaT " + Foam::name(dt) + " s exceeds the explicit limit "
              + Foam::name(lim.first) + " s of the " + *lim.second
              + ". Use deltaT <= " + Foam::name(0.5*lim.first) + " s"
              + (lim.second == &bendingWhy_
                ? ", or implicit bending (linearHingeCoeffs { implicit true; })"
                : ", or a softer contact (smaller Bev, larger cutoff)")
            );
        }
    }
}


void Foam::fiberStepGuard::growReferences
(
    const std::vector<fiberCore::FlowSample>& s,
    const fiberCore::SampleLayout& lay,
    const int N
)
{
    // The references grow with what the fibers sample (an unsteady flow:
    // the first sample of each segment)
    for (int i = 0; i < N; ++i)
    {
        const fiberCore::FlowSample& si = s[lay.begin[i]];
        Uref_ = max(Uref_, si.u.norm());
        gdotRef_ = max(gdotRef_, 2*si.Omega.norm());
        if (si.hasGradU)
        {
            const fiberCore::Matrix3 D = 0.5*(si.gradU + si.gradU.transpose());
            gdotRef_ = max(gdotRef_, std::sqrt(2*D.squaredNorm()));
        }
    }
}


void Foam::fiberStepGuard::checkFiber
(
    const fiberCore::FiberSet& all,
    const int f,
    const fiberCore::FiberStepper& stepper,
    const scalar t0,
    const scalar dt
)
{
    const std::vector<fiberCore::FlowSample>& s = stepper.samples();
    const fiberCore::SampleLayout& lay = stepper.layout();
    const int N = all.nSegments(f);
    const int k0 = all.segBegin(f);
    const int h0 = all.hingeBegin(f);
    const scalar L = all.contourLength(f);

    growReferences(s, lay, N);

    const scalar bound = velocityFactor_*(Uref_ + gdotRef_*L);
    for (int i = 0; i < N; ++i)
    {
        const int k = k0 + i;
        const fiberCore::Vector3& p = all.p[k];
        for (int q = lay.begin[i]; q < lay.begin[i + 1]; ++q)
        {
            const fiberCore::Vector3 vq =
                all.v[k] + all.w[k].cross(lay.s[q]*p);
            const scalar slip = (vq - s[q].u).norm();
            if (!std::isfinite(slip))
            {
                violation
                (
                    "fiber " + Foam::name(label(all.id[f])) + ", segment "
                  + Foam::name(i) + ", step from time " + Foam::name(t0)
                  + ": a non-finite velocity or flow sample (v "
                  + Foam::name(all.v[k].norm()) + " m/s, w "
                  + Foam::name(all.w[k].norm()) + " rad/s, u "
                  + Foam::name(s[q].u.norm()) + " m/s)"
                );
                return;
            }
            if (slip > bound && slip > bound + elasticSpeed(all, f, L))
            {
                violation
                (
                    "fiber " + Foam::name(label(all.id[f])) + ", segment "
                  + Foam::name(i) + ", step from time " + Foam::name(t0)
                  + " by " + Foam::name(dt) + " s: speed relative to the"
                  + " flow |v - u| = " + Foam::name(slip) + " m/s beyond "
                  + Foam::name(velocityFactor_) + " (U_ref + gdot_ref L) = "
                  + Foam::name(bound) + " m/s plus the elastic recoil "
                  + Foam::name(elasticSpeed(all, f, L)) + " m/s at "
                  + Foam::name(vector(all.x[h0 + i].x(), all.x[h0 + i].y(),
                        all.x[h0 + i].z()))
                  + ": deltaT too large for the stiffness (bending,"
                  + " contact) or a contact first seen at deep overlap"
                );
                return;
            }
        }
        // The centre's displacement relative to the fluid (the mean of
        // the segment's samples: both layouts are symmetric about the
        // centre): advection with the flow is exact at any step
        fiberCore::Vector3 uc = fiberCore::Vector3::Zero();
        for (int q = lay.begin[i]; q < lay.begin[i + 1]; ++q)
        {
            uc += s[q].u;
        }
        uc /= std::max(1, lay.begin[i + 1] - lay.begin[i]);
        const fiberCore::Vector3 vc =
            all.v[k] + all.w[k].cross(0.5*all.l[k]*p) - uc;
        if (vc.norm()*dt > jumpFraction_*L)
        {
            violation
            (
                "fiber " + Foam::name(label(all.id[f])) + ", segment "
              + Foam::name(i) + ", step from time " + Foam::name(t0)
              + " by " + Foam::name(dt) + " s: the centre moves "
              + Foam::name(vc.norm()*dt) + " m relative to the flow, more than "
              + Foam::name(jumpFraction_) + " L = "
              + Foam::name(jumpFraction_*L) + " m: reduce deltaT"
            );
            return;
        }
    }
}


Foam::scalar Foam::fiberStepGuard::elasticSpeed
(
    const fiberCore::FiberSet& all,
    const int f,
    const scalar L
) const
{
    // A bent fiber relaxes through its modes at rates up to the stiffest
    // fiber's fastest, hinge displacements below theta_max L: speeds up to
    // k lambda_max theta_max L, whatever the flow (a fiber seeded bent in
    // still fluid). Only computed when the flow's bound is exceeded
    scalar theta = 0;
    for (int j = 1; j < all.nSegments(f); ++j)
    {
        theta = max(theta, all.hingeAngle(f, j));
    }
    return velocityFactor_*hingeRate_*theta*L;
}


void Foam::fiberStepGuard::checkOverlap
(
    const fiberCore::FiberSet& all,
    const contactModel& contact,
    const scalar t0
) const
{
    const fiberCore::LargestContact& c = contact.largest();
    if (forceBound_ <= 0 || c.fN <= forceBound_)
    {
        return;
    }
    const int fi = all.fiberOf(c.i);
    const int fj = all.fiberOf(c.j);
    const scalar a = 0.5*all.material[fi].d;
    violation
    (
        "fiber " + Foam::name(label(all.id[fi])) + ", segment "
      + Foam::name(c.i - all.segBegin(fi)) + " and fiber "
      + Foam::name(label(all.id[fj])) + ", segment "
      + Foam::name(c.j - all.segBegin(fj)) + ", step from time "
      + Foam::name(t0) + ": contact force " + Foam::name(c.fN)
      + " N, overlap " + Foam::name
        (
            contact.parameters().ev.overlapUnderLoad(c.fN, a)
        )
      + " m, beyond the bound " + Foam::name(overlapBound_) + " m (force "
      + Foam::name(forceBound_) + " N: ten times the load of a contact that"
      + " holds the longest fiber in the strongest shear). Fibers that"
      + " overlap this deep at the start were seeded crossing (fiberSeed's"
      + " generated packings keep them apart); later, the contact is"
      + " stiffer than the step: reduce deltaT, or soften it (smaller Bev)"
    );
}


void Foam::fiberStepGuard::checkSegment
(
    const fiberCloud& cloud,
    const fiberSegment& s,
    const fiberCore::PlanarMode& planar
) const
{
    const bool finite =
        std::isfinite(mag(s.position())) && std::isfinite(mag(s.v()))
     && std::isfinite(mag(s.w())) && std::isfinite(mag(s.direction()));
    if (!finite || mag(mag(s.direction()) - 1) > 1e-9)
    {
        violation
        (
            "at the write of time " + cloud.time().timeName()
          + ": fiber " + Foam::name(s.fiberId()) + ", segment "
          + Foam::name(s.segmentIndex()) + " has "
          + (finite ? "a direction of length "
              + Foam::name(mag(s.direction())) : string("non-finite fields"))
        );
    }
    const vector normal = toFoam(planar.n);
    if (planar.on() && mag(s.direction() & normal) > 1e-12)
    {
        violation
        (
            "at the write of time " + cloud.time().timeName()
          + ": fiber " + Foam::name(s.fiberId()) + ", segment "
          + Foam::name(s.segmentIndex()) + " leaves the plane of the 2-D"
          + " mesh: its direction has " + Foam::name(s.direction() & normal)
          + " along the normal"
        );
    }
}


void Foam::fiberStepGuard::checkChains
(
    const fiberCloud& cloud,
    std::vector<const fiberSegment*>& segs,
    const UList<periodicTransform>& shifts
) const
{
    sortIntoChains
    (
        segs,
        [](const fiberSegment* s)
        {
            return chainKey(s->fiberId(), s->segmentIndex());
        }
    );
    for (size_t j = 1; j < segs.size(); ++j)
    {
        const fiberSegment& a = *segs[j - 1];
        const fiberSegment& b = *segs[j];
        if
        (
            a.fiberId() != b.fiberId()
         || a.status() >= fiberCloud::statusOutlet
         || b.status() >= fiberCloud::statusOutlet
        )
        {
            continue;
        }
        // (the chains are unwrapped: across a cyclic pair the particles
        // meet in the image)
        scalar gap = mag(b.startHinge() - a.endHinge());
        for (const periodicTransform& T : shifts)
        {
            gap = min(gap, mag(T.map(b.startHinge()) - a.endHinge()));
        }
        if (gap > 1e-8*max(a.length(), b.length()))
        {
            violation
            (
                "at the write of time " + cloud.time().timeName()
              + ": fiber " + Foam::name(a.fiberId()) + " is open between"
              + " segments " + Foam::name(a.segmentIndex()) + " and "
              + Foam::name(b.segmentIndex()) + " (gap " + Foam::name(gap)
              + " m)"
            );
        }
    }
}


void Foam::fiberStepGuard::checkInvariants
(
    const fiberCloud& cloud,
    const UList<periodicTransform>& shifts,
    const fiberCore::PlanarMode& planar,
    const scalar lengthStart,
    const scalar lengthOut
) const
{
    std::vector<const fiberSegment*> segs;
    segs.reserve(cloud.size());
    scalar total = 0;
    for (const fiberSegment& s : cloud)
    {
        segs.push_back(&s);
        total += s.length();
        checkSegment(cloud, s, planar);
    }
    checkChains(cloud, segs, shifts);

    // The sum of n lengths carries at most n eps of it in roundoff
    reduce(total, sumOp<scalar>());
    const label n = returnReduce(label(segs.size()), sumOp<label>());
    const scalar tol = 2*(n + 1)*SMALL*lengthStart;
    if (mag(total + lengthOut - lengthStart) > tol)
    {
        violation
        (
            "at the write of time " + cloud.time().timeName()
          + ": total fiber length " + Foam::name(total) + " m + "
          + Foam::name(lengthOut) + " m left through outlets differs from"
          + " the start's " + Foam::name(lengthStart) + " m by more than"
          + " the roundoff " + Foam::name(tol) + " m"
        );
    }
}


// ************************************************************************* //
