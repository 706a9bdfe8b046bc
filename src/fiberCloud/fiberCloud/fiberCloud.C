/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberCloud.H"
#include "fvMesh.H"
#include "HashSet.H"
#include "MinMax.H"
#include "hydrodynamicsModel.H"
#include "flowProviderModel.H"
#include "integratorModel.H"
#include "bendingModel.H"
#include "contactModel.H"
#include "frictionModel.H"
#include "wallModel.H"
#include "breakageModel.H"
#include "state/FiberSet.H"
#include "integrate/FiberStepper.H"
#include "breakage/HingeBreakage.H"
#include "geometry/ClosestPoints.H"
#include "neighbour/VerletList.H"
#include "periodicShifts.H"
#include "fiberEulerianFields.H"
#include <algorithm>
#include <cstdio>
#include <map>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::fiberCloud::defaultName("fiberCloud");


//- The core objects of contact and breakage, and their workspace
struct Foam::fiberCloud::coreWork
{
    fiberCore::ContactParameters par;
    std::unique_ptr<fiberCore::VerletList> verlet;
    std::unique_ptr<fiberCore::HingeBreakage> breakage;
    fiberCore::SegmentLoads loads;
    std::vector<fiberCore::Segment> segments;
    std::vector<fiberCore::SegmentId> ids;

    //- gather: the particles sorted by (fiberId, segmentIndex)
    struct segmentRef
    {
        label fiberId;
        label index;
        fiberSegment* s;
    };
    std::vector<segmentRef> byFiber;
    std::vector<fiberCore::Vector3> dirs;
    std::vector<Foam::label> xform;
    std::vector<double> lengths;

    //- step: the cells of one fiber's segments
    labelList cells;

    //- step, scatter: the fibers by the cell of their segment 0, the
    //  order in which they are stepped and tracked (mesh data of
    //  neighbouring fibers stays in cache; no result depends on it:
    //  fibers are independent within the step). Empty after a split
    std::vector<int> order;
};


namespace
{
    fiberCore::Vector3 toEigen(const Foam::vector& v)
    {
        return fiberCore::Vector3(v.x(), v.y(), v.z());
    }

    Foam::vector toFoam(const fiberCore::Vector3& v)
    {
        return Foam::vector(v.x(), v.y(), v.z());
    }

    //- Time's time-name precision (a protected static: read through a
    //  derived class, never instantiated)
    struct timePrecision : public Foam::Time
    {
        static int get()
        {
            return precision_;
        }
    };

    //- The clock as a hex float (exact; written beside the 17 digits for
    //  whoever reads the state by eye)
    std::string hexClock(const double t)
    {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%a", t);
        return buf;
    }

    //- A time with 17 significant digits (round trip), for messages
    std::string digits17(const double t)
    {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%.17g", t);
        return buf;
    }
    //- A flow that adds the time stamp counter ticks of its samples to a
    //  counter (profile)
    class timedFlow
    :
        public fiberCore::FlowField
    {
        const fiberCore::FlowField& flow_;
        double& seconds_;

    public:

        timedFlow(const fiberCore::FlowField& flow, double& seconds)
        :
            flow_(flow),
            seconds_(seconds)
        {}

        void sample
        (
            const fiberCore::Vector3* x,
            int n,
            double t,
            fiberCore::FlowSample* out
        ) const override
        {
            const double t0 = Foam::fiberProfile::ticks();
            flow_.sample(x, n, t, out);
            seconds_ += Foam::fiberProfile::ticks() - t0;
        }
    };
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberCloud::readProperties()
{
    properties_.reset
    (
        new IOdictionary
        (
            IOobject
            (
                name() + "Properties",
                mesh_.time().constant(),
                mesh_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            )
        )
    );
    const dictionary& dict = properties_();
    Info<< "Reading " << dict.name() << nl;

    const dictionary& mat = dict.subDict("material");
    // rho > 0: eta = rho nu must not vanish (singular chain system)
    rho_ = mat.getCheck<scalar>("rho", scalarMinMax(VSMALL, GREAT));
    E_ = mat.getCheck<scalar>("E", scalarMinMax::ge(0));
    sigmaU_ = mat.getCheck<scalar>("sigmaU", scalarMinMax::ge(0));
    Info<< "    material: rho " << rho_ << " kg/m^3, E " << E_
        << " Pa, sigmaU " << sigmaU_ << " Pa" << nl;

    hydrodynamics_ = hydrodynamicsModel::New(dict);
    flowProvider_ = flowProviderModel::New(dict, mesh_, rho_);
    integrator_ = integratorModel::New(dict);
    bending_ = bendingModel::New(dict);
    contact_ = contactModel::New(dict, rho_);
    friction_ = frictionModel::New(dict);
    wall_ = wallModel::New(dict, mesh_);
    breakage_ = breakageModel::New(dict);
    if (!contact_->active() && (friction_->active() || wall_->active()))
    {
        FatalIOErrorInFunction(dict)
            << (friction_->active() ? "friction" : "wall")
            << " acts through the contact law: it needs an active contact"
            << " model (contact { model excludedVolume; ... })"
            << exit(FatalIOError);
    }

    logInterval_ =
        dict.getCheckOrDefault<label>("logInterval", 100, labelMinMax::ge(1));
    orientationInterval_ = dict.getCheckOrDefault<label>
    (
        "orientationInterval", 0, labelMinMax::ge(0)
    );
    eulerianFields_ = fiberEulerianFields::select(dict);
    profile_.enable(dict.getOrDefault<bool>("profile", false));
    Info<< "    logInterval " << logInterval_ << ", orientationInterval "
        << orientationInterval_ << ", eulerianFields "
        << flatOutput(eulerianFields_)
        << (profile_.on() ? ", profile on" : "")
        << nl << endl;

    stepper_.reset
    (
        new fiberCore::FiberStepper
        (
            hydrodynamics_->core(),
            integrator_->settings(bending_->settings()),
            16
        )
    );
}


void Foam::fiberCloud::readState()
{
    IOobject io
    (
        "fiberCloudState",
        mesh_.time().timeName(),
        "uniform"/cloud::prefix/name(),
        mesh_,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE,
        false
    );
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        IOdictionary state(io);
        totalSteps_ = state.get<label>("totalSteps");
        nextFiberId_ = state.get<label>("nextFiberId");
        nBroken_ = state.get<label>("nBroken");
        nRemoved_ = state.get<label>("nRemoved");
        lRef_ = state.get<scalar>("lRef");
        // The clock (written by this build; older states have none)
        restored_ = state.readIfPresent("time", time_);
        state.readIfPresent("deltaT", lastDeltaT_);
        Info<< "fiberCloud " << name() << ": restart state from "
            << state.objectPath() << ": step " << totalSteps_
            << ", next fiber id " << nextFiberId_;
        if (restored_)
        {
            Info<< ", clock " << hexClock(time_).c_str() << " = "
                << digits17(time_).c_str() << " s (time name "
                << mesh_.time().timeName() << ", difference "
                << time_ - mesh_.time().value() << " s)";
        }
        else
        {
            Info<< ", no clock (state of an older build): the time name's"
                << " value is used";
        }
        Info<< nl << endl;
        checkClock(mesh_.time().value(), "at the restart");
    }
}


void Foam::fiberCloud::checkClock
(
    const scalar runTimeValue,
    const char* where
) const
{
    // A time name carries Time::precision() significant digits (general
    // format): rounding up to half a unit of its last digit, and Time
    // accepts a name within min(10^-precision, 0.1 deltaT) of the value
    const scalar t = max(mag(time_), mag(runTimeValue));
    const scalar dt = mag(mesh_.time().deltaTValue());
    const int digits = timePrecision::get();
    // (plus the roundoff of the two sums of the deltaTs since)
    const scalar tol =
        0.5*pow(10.0, 1 - digits)*t + pow(10.0, -digits)
      + (16 + nEvolve_)*SMALL*(t + dt);
    if (mag(time_ - runTimeValue) > tol)
    {
        FatalErrorInFunction
            << "Cloud " << name() << ": its clock " << digits17(time_).c_str()
            << " s (uniform/lagrangian/" << name() << "/fiberCloudState)"
            << " and the case's time " << digits17(runTimeValue).c_str()
            << " s "
            << where << " differ by " << time_ - runTimeValue << " s, more"
            << " than the rounding of the time name (" << tol << " s)." << nl
            << "    The state belongs to another time (copied time"
            << " directory?) or the case's deltaT was changed outside"
            << " the time loop: remove fiberCloudState's entry time to"
            << " restart at the time name's value" << exit(FatalError);
    }
}


void Foam::fiberCloud::startModels()
{
    coreWork& cw = *work_;
    cw.breakage.reset(new fiberCore::HingeBreakage(breakage_->period()));
    if (!contact_->active() || fibers_->nSegments() == 0)
    {
        // (an empty cloud never gains fibers: no neighbour list needed)
        return;
    }

    const fiberCore::FiberSet& all = *fibers_;
    scalar aMax = 0;
    scalar lMax = 0;
    scalar lMin = GREAT;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        aMax = max(aMax, 0.5*all.material[f].d);
    }
    for (const double l : all.l)
    {
        lMax = max(lMax, l);
        lMin = min(lMin, l);
    }
    if (lRef_ <= 0)
    {
        lRef_ = lMax;
    }
    cw.par = contact_->parameters(lRef_);
    friction_->set(cw.par, contact_->shearRateRef(), lRef_);
    const scalar cutoff = cw.par.ev.cutoffDistance(aMax, aMax, aMax);
    const label nEx = contact_->nExcluded() > 0
        ? contact_->nExcluded() : (lMin < cutoff ? 2 : 1);

    // Periodic axes from the cyclic translations (axis-aligned only)
    if (rotational_)
    {
        // The neighbour search is periodic by translations only
        FatalErrorInFunction
            << "Cloud " << name() << ": contacts on a mesh with a rotational"
            << " cyclic patch pair are not supported (pairs across it would"
            << " not be found): switch the contact model off"
            << exit(FatalError);
    }
    fiberCore::PeriodicBox box;
    for (const periodicTransform& T : shifts_)
    {
        const vector& s = T.s;
        const direction k = findMax(cmptMag(s));
        if (mag(s) - mag(s[k]) > 1e-9*mag(s))
        {
            FatalErrorInFunction
                << "Cloud " << name() << ": contacts across the cyclic"
                << " translation " << s << " (not along an axis) are not"
                << " supported" << exit(FatalError);
        }
        box.periodic[k] = true;
        box.length[k] = mag(s);
    }
    try
    {
        cw.verlet.reset
        (
            new fiberCore::VerletList(cutoff, contact_->skin(aMax), box, nEx)
        );
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "Cloud " << name() << ": " << e.what() << exit(FatalError);
    }
    Info<< "fiberCloud " << name() << ": contact Aev " << cw.par.ev.Aev
        << " N, Bev " << cw.par.ev.Bev << ", cutoff " << cw.par.ev.hCut
        << " (axis distance " << cutoff << " m), skin "
        << contact_->skin(aMax) << " m, nExcluded " << nEx << ", lRef "
        << lRef_ << " m, mu " << cw.par.mu << ", epsV " << cw.par.epsV
        << " m/s; overlap at 10 Aev: "
        << cw.par.ev.overlapUnderLoad(10*cw.par.ev.Aev, aMax) << " m" << nl
        << endl;
}


void Foam::fiberCloud::gather()
{
    // Sort by (fiberId, segmentIndex): fibers in id order, deterministic.
    // The particles usually are in that order already (checked in O(n));
    // the work arrays and the FiberSet keep their storage between steps
    using segmentRef = coreWork::segmentRef;
    std::vector<segmentRef>& byFiber = work_->byFiber;
    byFiber.clear();
    byFiber.reserve(size());
    for (fiberSegment& s : *this)
    {
        byFiber.push_back({s.fiberId(), s.segmentIndex(), &s});
    }
    const auto before = [](const segmentRef& a, const segmentRef& b)
    {
        return a.fiberId < b.fiberId
            || (a.fiberId == b.fiberId && a.index < b.index);
    };
    if (!std::is_sorted(byFiber.begin(), byFiber.end(), before))
    {
        std::sort(byFiber.begin(), byFiber.end(), before);
    }

    if (!fibers_)
    {
        fibers_ = std::make_unique<fiberCore::FiberSet>();
    }
    fiberCore::FiberSet* fs = fibers_.get();
    fs->x.clear();
    fs->p.clear();
    fs->l.clear();
    fs->v.clear();
    fs->w.clear();
    fs->vHist.clear();
    fs->wHist.clear();
    fs->hasHistory.clear();
    fs->material.clear();
    fs->id.clear();
    fs->segOffset.assign(1, 0);
    fs->nextId = 0;
    segs_.clear();
    family_.clear();
    familyIndex_.clear();
    std::vector<fiberCore::Vector3>& dirs = work_->dirs;
    std::vector<double>& lengths = work_->lengths;
    std::vector<fiberSegment*> chain;
    for (size_t b = 0; b < byFiber.size();)
    {
        const label fiberId = byFiber[b].fiberId;
        size_t e = b + 1;
        while (e < byFiber.size() && byFiber[e].fiberId == fiberId)
        {
            ++e;
        }
        chain.clear();
        for (size_t j = b; j < e; ++j)
        {
            chain.push_back(byFiber[j].s);
        }
        b = e;

        const scalar d = chain[0]->diameter();
        dirs.clear();
        lengths.clear();
        for (label i = 0; i < label(chain.size()); ++i)
        {
            const fiberSegment& s = *chain[i];
            if (s.segmentIndex() != i)
            {
                FatalErrorInFunction
                    << "Fiber " << fiberId << " of cloud " << name()
                    << ": segment indices must be 0.." << label(chain.size()) - 1
                    << ", found " << s.segmentIndex() << " at position " << i
                    << " (a missing or repeated segment)" << exit(FatalError);
            }
            if (s.diameter() != d)
            {
                FatalErrorInFunction
                    << "Fiber " << fiberId << " of cloud " << name()
                    << ": segment " << i << " has diameter " << s.diameter()
                    << ", segment 0 has " << d
                    << " (one diameter per fiber)" << exit(FatalError);
            }
            dirs.push_back(toEigen(s.direction()));
            lengths.push_back(s.length());
        }

        // The first hinge from the first segment whose particle sits at
        // its centre (a segment parked on an outlet or wall face does not)
        label ref = 0;
        while (ref < label(chain.size()) && chain[ref]->status() >= statusOutlet)
        {
            ++ref;
        }
        if (ref == label(chain.size()))
        {
            ref = 0;
        }
        fiberCore::Vector3 x0 = toEigen(chain[ref]->startHinge());
        for (label i = ref - 1; i >= 0; --i)
        {
            x0 -= lengths[i]*dirs[i].normalized();
        }

        // Across a rotational cyclic the particles beyond it hold their
        // direction and rates in their own cell's frame: map each into the
        // frame of the reference particle by the transform that makes the
        // chain continuous (the image of its start hinge nearest to the
        // chain's hinge; a parked segment: its neighbour's transform)
        std::vector<label>& xf = work_->xform;
        xf.assign(chain.size(), -1);
        if (rotational_)
        {
            fiberCore::Vector3 xi = x0;
            for (label i = 0; i < label(chain.size()); ++i)
            {
                const fiberSegment& s = *chain[i];
                if (i > ref && s.status() < statusOutlet)
                {
                    const point h(s.startHinge());
                    const point want(xi.x(), xi.y(), xi.z());
                    scalar best = magSqr(h - want);
                    forAll(shifts_, j)
                    {
                        const scalar e = magSqr(shifts_[j].map(h) - want);
                        if (e < best)
                        {
                            best = e;
                            xf[i] = j;
                        }
                    }
                }
                else if (i > ref)
                {
                    xf[i] = xf[i - 1];
                }
                if (xf[i] >= 0)
                {
                    dirs[i] = toEigen(shifts_[xf[i]].rotate(s.direction()));
                }
                xi += lengths[i]*dirs[i].normalized();
            }
        }

        fiberCore::FiberMaterial m;
        m.d = d;
        m.E = E_;
        m.sigmaU = sigmaU_;
        const int f = fs->addFiber(x0, dirs, lengths, m, fiberId);

        // Rates and AB2 history from the particles (written at write times:
        // a restart continues exactly)
        const int k0 = fs->segBegin(f);
        for (label i = 0; i < label(chain.size()); ++i)
        {
            const fiberSegment& s = *chain[i];
            if (xf[i] >= 0)
            {
                const periodicTransform& T = shifts_[xf[i]];
                fs->v[k0 + i] = toEigen(T.rotate(s.v()));
                fs->w[k0 + i] = toEigen(T.rotate(s.w()));
                fs->vHist[k0 + i] = toEigen(T.rotate(s.vHist()));
                fs->wHist[k0 + i] = toEigen(T.rotate(s.wHist()));
            }
            else
            {
                fs->v[k0 + i] = toEigen(s.v());
                fs->w[k0 + i] = toEigen(s.w());
                fs->vHist[k0 + i] = toEigen(s.vHist());
                fs->wHist[k0 + i] = toEigen(s.wHist());
            }
            segs_.push_back(chain[i]);
            family_.push_back(s.family());
            familyIndex_.push_back(s.familyIndex());
        }
        fs->hasHistory[f] = chain[0]->hasHistory() ? 1 : 0;
    }
    fs->nextId = std::max(fs->nextId, long(nextFiberId_));

    std::vector<int>& order = work_->order;
    order.resize(fs->nFibers());
    for (int f = 0; f < fs->nFibers(); ++f)
    {
        order[f] = f;
    }
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](const int a, const int b)
        {
            return segs_[fs->segBegin(a)]->cell()
                < segs_[fs->segBegin(b)]->cell();
        }
    );
}


void Foam::fiberCloud::updateFamilies()
{
    // Fibers born from one split keep the pre-split fiber as their contact
    // "family" (SegmentId: family id, index in the pre-split fiber), so the
    // two new ends stay excluded like the hinge neighbours they were. The
    // family ends when, for every cut hinge, the segments on either side
    // are farther apart than the contact cut-off.
    const fiberCore::FiberSet& all = *fibers_;
    std::map<label, std::vector<int>> members;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        const label fam = family_[all.segBegin(f)];
        if (fam >= 0)
        {
            members[fam].push_back(f);
        }
    }
    for (const auto& entry : members)
    {
        bool apart = true;
        for (const int f : entry.second)
        {
            const int kLast = all.segBegin(f + 1) - 1;
            for (const int g : entry.second)
            {
                const int kFirst = all.segBegin(g);
                if (familyIndex_[kFirst] != familyIndex_[kLast] + 1)
                {
                    continue;
                }
                const fiberCore::Segment A = all.segment(f, kLast);
                const fiberCore::Segment B = all.segment(g, kFirst);
                const fiberCore::ClosestPoints c = fiberCore::closestPoints(A, B);
                const double a = 0.5*all.material[f].d;
                if (c.G.norm() < work_->par.ev.cutoffDistance(a, a, a))
                {
                    apart = false;
                }
            }
        }
        if (apart)
        {
            for (const int f : entry.second)
            {
                for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
                {
                    family_[k] = -1;
                    familyIndex_[k] = k - all.segBegin(f);
                }
            }
        }
    }
}


void Foam::fiberCloud::contactLoads()
{
    const fiberCore::FiberSet& all = *fibers_;
    coreWork& cw = *work_;
    nContacts_ = 0;
    nWallContacts_ = 0;

    updateFamilies();
    all.toSegments(cw.segments);
    cw.ids.resize(all.nSegments());
    for (int f = 0; f < all.nFibers(); ++f)
    {
        for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
        {
            cw.ids[k] = family_[k] >= 0
              ? fiberCore::SegmentId{int(family_[k]), int(familyIndex_[k])}
              : fiberCore::SegmentId{int(all.id[f]), k - all.segBegin(f)};
        }
    }
    try
    {
        cw.verlet->update(cw.segments, cw.ids);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "Cloud " << name() << ": " << e.what() << exit(FatalError);
    }

    cw.loads.reset(all.nSegments());
    static const std::vector<fiberCore::Vector3> atRest;
    const bool fr = friction_->active();
    nContacts_ = fiberCore::addContactLoads
    (
        cw.segments, fr ? all.v : atRest, fr ? all.w : atRest,
        cw.verlet->pairs(), cw.par, cw.loads
    );
    if (wall_->active())
    {
        nWallContacts_ = wall_->contactLoads
        (
            cw.segments, fr ? all.v : atRest, fr ? all.w : atRest,
            cw.par, cw.loads
        );
    }
}


void Foam::fiberCloud::step(const scalar t0, const scalar dt)
{
    fiberCore::FiberSet& all = *fibers_;
    const fiberCore::SegmentLoads* loads =
        contact_->active() && work_->verlet ? &work_->loads : nullptr;

    // Profile: the flow provider's part of the step in time stamp counter
    // ticks (a CPU-time clock read costs microseconds in a VM, too much
    // per fiber), its CPU time the step's in the ratio of the ticks
    double tSample = 0;
    const timedFlow timed(*flowProvider_, tSample);
    const fiberCore::FlowField& flow =
        profile_.on() ? static_cast<const fiberCore::FlowField&>(timed)
      : *flowProvider_;
    const double tStep = profile_.start();
    const double ticksStep = profile_.on() ? fiberProfile::ticks() : 0;

    const std::vector<int>& order = work_->order;
    for (int o = 0; o < all.nFibers(); ++o)
    {
        const int f = order[o];
        const int N = all.nSegments(f);
        const int k0 = all.segBegin(f);
        const int h0 = all.hingeBegin(f);

        // The flow provider's point location starts at this fiber's cell;
        // per-segment interpolation (cellCentreGradient) uses all its cells
        const double tSet = profile_.on() ? fiberProfile::ticks() : 0;
        labelList& cellsWork = work_->cells;
        if (cellsWork.size() < N)
        {
            cellsWork.setSize(2*N);
        }
        const labelUList cells(cellsWork.begin(), N);
        for (label i = 0; i < N; ++i)
        {
            cellsWork[i] = segs_[k0 + i]->cell();
        }
        flowProvider_->setFiber(cells, &all.x[h0], &all.p[k0], &all.l[k0]);
        if (profile_.on())
        {
            tSample += fiberProfile::ticks() - tSet;
        }
        const fiberCore::SolveStatus st =
            stepper_->stepFiber(all, f, flow, t0, dt, loads);

        bool finite = st.ok();
        for (int i = 0; finite && i <= N; ++i)
        {
            finite = all.x[h0 + i].allFinite()
                && (i == N || all.p[k0 + i].allFinite());
        }
        if (!finite)
        {
            const fiberCore::FiberMaterial& m = all.material[f];
            FatalErrorInFunction
                << "Fiber " << all.id[f] << " (" << N << " segments, d "
                << m.d << " m) of cloud " << name() << ", step from time "
                << t0 << " by deltaT " << dt << ": "
                << (st.ok() ? "non-finite hinge positions or directions"
                    : st.message())
                << " (info " << st.info << ", constraint residual "
                << st.constraintResidual << ", balance residual "
                << st.balanceResidual << ")" << nl
                << "Suspect parameter: ";
            if (st.code == fiberCore::SolveCode::singular)
            {
                FatalError
                    << "the viscosity eta = rho nu (material rho " << rho_
                    << ", the flow's nu) or the diameter d";
            }
            else if (st.code == fiberCore::SolveCode::residual)
            {
                FatalError
                    << "integrator residualTol, or deltaT too large for the"
                    << " bending stiffness E " << E_;
            }
            else
            {
                FatalError
                    << "deltaT " << dt << " too large for the bending"
                    << " stiffness E " << E_ << " (use implicit bending),"
                    << " or a non-finite flow sample (flowProvider)";
                if (contact_->active())
                {
                    FatalError
                        << ", or for the contact stiffness (Bev, Aev:"
                        << " shearRateRef dt < 2 a/(Bev l))";
                }
            }
            FatalError << exit(FatalError);
        }
    }
    if (profile_.on())
    {
        const double ticks = fiberProfile::ticks() - ticksStep;
        const double cpu = fiberProfile::cpuNow() - tStep;
        const double sampled = ticks > 0 ? cpu*tSample/ticks : 0;
        profile_.add(fiberProfile::sample, sampled);
        profile_.add(fiberProfile::solve, cpu - sampled);
    }
}


void Foam::fiberCloud::breakFibers()
{
    fiberCore::FiberSet& all = *fibers_;
    const long firstNew = all.nextId;

    // The family each segment joins if its fiber is cut now
    std::vector<label> fam(family_), famIndex(familyIndex_);
    for (int f = 0; f < all.nFibers(); ++f)
    {
        for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
        {
            if (fam[k] < 0)
            {
                fam[k] = all.id[f];
                famIndex[k] = k - all.segBegin(f);
            }
        }
    }

    const int cuts = work_->breakage->check(all, totalSteps_);
    nextFiberId_ = all.nextId;
    if (cuts == 0)
    {
        return;
    }
    nBroken_ += cuts;
    work_->order.clear();
    for (int f = 0; f < all.nFibers(); ++f)
    {
        if (all.id[f] >= firstNew && contact_->active())
        {
            for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
            {
                family_[k] = fam[k];
                familyIndex_[k] = famIndex[k];
            }
        }
    }
}


void Foam::fiberCloud::scatter(const scalar t)
{
    const fiberCore::FiberSet& all = *fibers_;
    const Vector<label>& D = mesh_.solutionD();
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    std::vector<fiberSegment*> removed;
    const std::vector<int>& order = work_->order;
    const bool ordered = int(order.size()) == all.nFibers();
    for (int o = 0; o < all.nFibers(); ++o)
    {
        const int f = ordered ? order[o] : o;
        const int k0 = all.segBegin(f);
        const int h0 = all.hingeBegin(f);
        const int N = all.nSegments(f);
        bool allOut = true;
        for (label i = 0; i < N; ++i)
        {
            const int k = k0 + i;
            fiberSegment& s = *segs_[k];
            const vector p(toFoam(all.p[k]));
            point c(toFoam(all.x[h0 + i]) + 0.5*all.l[k]*p);

            // 2-D (one cell thick, empty patches): the centre stays in the
            // mesh's plane
            for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
            {
                if (D[cmpt] == -1)
                {
                    c[cmpt] = s.position()[cmpt];
                }
            }

            s.fiberId() = all.id[f];
            s.segmentIndex() = i;
            s.direction() = p;
            s.v() = toFoam(all.v[k]);
            s.w() = toFoam(all.w[k]);
            s.vHist() = toFoam(all.vHist[k]);
            s.wHist() = toFoam(all.wHist[k]);
            s.hasHistory() = all.hasHistory[f];
            s.family() = family_[k];
            s.familyIndex() = familyIndex_[k];
            s.hingeAngle() = i == 0 ? 0 : all.hingeAngle(f, i);
            s.status() = family_[k] >= 0 ? statusInFamily : statusActive;

            // Through the internal faces to the new centre
            s.track(c - s.position(), 0);
            if
            (
                s.onBoundaryFace()
             && magSqr(s.position() - c) > sqr(1e-9*s.length())
            )
            {
                // Stopped on a boundary face short of the centre: through
                // a cyclic pair (shift it back in) or out of the domain
                point target = c;
                label celli = mesh_.findCell(c);
                label used = -1;
                forAll(shifts_, j)
                {
                    if (celli >= 0)
                    {
                        break;
                    }
                    target = shifts_[j].map(c);
                    celli = mesh_.findCell(target);
                    used = j;
                }
                if (celli >= 0)
                {
                    s.relocate(target, celli);
                    if (used >= 0 && shifts_[used].rotates)
                    {
                        // Into the frame of the cell that holds it
                        const periodicTransform& T = shifts_[used];
                        s.direction() = T.rotate(s.direction());
                        s.v() = T.rotate(s.v());
                        s.w() = T.rotate(s.w());
                        s.vHist() = T.rotate(s.vHist());
                        s.wHist() = T.rotate(s.wHist());
                    }
                }
                else
                {
                    // Outside: parked on the face where it stopped. Beyond
                    // an outlet (a "patch") the fiber leaves once all its
                    // segments are out; beyond any other boundary (a wall
                    // the contact did not hold) it is kept
                    const label patchi = pbm.whichPatch(s.face());
                    const bool outlet =
                        patchi >= 0 && pbm[patchi].type() == polyPatch::typeName;
                    s.status() = outlet ? statusOutlet : statusBeyondWall;
                }
            }
            allOut = allOut && s.status() == statusOutlet;
        }
        if (allOut)
        {
            removed.insert(removed.end(), &segs_[k0], &segs_[k0] + N);
            ++nRemoved_;
        }
    }
    for (fiberSegment* s : removed)
    {
        deleteParticle(*s);
    }
    segs_.clear();
}


Foam::scalar Foam::fiberCloud::maxHingeAngle() const
{
    scalar a = 0;
    const fiberCore::FiberSet& all = *fibers_;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        for (int h = 1; h < all.nSegments(f); ++h)
        {
            a = max(a, all.hingeAngle(f, h));
        }
    }
    return a;
}


void Foam::fiberCloud::writeOrientations(const scalar t)
{
    if (!Pstream::master())
    {
        return;
    }
    if (!orientationFile_)
    {
        const fileName dir
        (
            mesh_.time().globalPath()/"postProcessing"/name()
           /mesh_.time().timeName(mesh_.time().startTime().value())
        );
        mkDir(dir);
        orientationFile_.reset(new OFstream(dir/"orientations.dat"));
        orientationFile_()
            << "# time fiberId nSegments ex ey ez p0x p0y p0z maxHingeAngle"
            << " cx cy cz" << nl
            << "# e: unit end-to-end vector (last hinge - first hinge),"
            << " p0: direction of segment 0, angle [rad], c: centre of"
            << " mass [m] (of the unwrapped chain, from segment 0's"
            << " particle)" << nl;
        orientationFile_().precision(12);
    }
    OFstream& os = orientationFile_();
    const fiberCore::FiberSet& all = *fibers_;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        const int N = all.nSegments(f);
        const int h0 = all.hingeBegin(f);
        const fiberCore::Vector3 e = (all.x[h0 + N] - all.x[h0]).normalized();
        const fiberCore::Vector3& p0 = all.p[all.segBegin(f)];
        scalar a = 0;
        for (int h = 1; h < N; ++h)
        {
            a = max(a, all.hingeAngle(f, h));
        }
        fiberCore::Vector3 c = fiberCore::Vector3::Zero();
        for (int i = 0; i < N; ++i)
        {
            const int k = all.segBegin(f) + i;
            c += all.l[k]*(all.x[h0 + i] + 0.5*all.l[k]*all.p[k]);
        }
        c /= all.contourLength(f);
        os  << t << ' ' << all.id[f] << ' ' << N << ' '
            << e.x() << ' ' << e.y() << ' ' << e.z() << ' '
            << p0.x() << ' ' << p0.y() << ' ' << p0.z() << ' ' << a << ' '
            << c.x() << ' ' << c.y() << ' ' << c.z() << nl;
    }
    os.flush();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberCloud::fiberCloud
(
    const fvMesh& mesh,
    const word& cloudName,
    const bool readFields,
    const bool dynamics
)
:
    // No class check on the positions header: decomposePar and
    // reconstructPar write it as Cloud<passiveParticle> (as for OpenFOAM's
    // own clouds, which read with checkClass false)
    Cloud<fiberSegment>(mesh, cloudName, false),
    mesh_(mesh),
    rho_(0),
    E_(0),
    sigmaU_(0),
    logInterval_(100),
    orientationInterval_(0),
    nSteps_(0),
    nEvolve_(0),
    totalSteps_(0),
    nextFiberId_(0),
    nBroken_(0),
    nRemoved_(0),
    lRef_(0),
    time_(mesh.time().value()),
    lastDeltaT_(mesh.time().deltaTValue()),
    restored_(false),
    nContacts_(0),
    nWallContacts_(0),
    nFibersNow_(0),
    nSegmentsNow_(0),
    lastLog_(std::chrono::steady_clock::now())
{
    if (readFields)
    {
        fiberSegment::readFields(*this);
    }
    else
    {
        // A fresh cloud: forget any positions found on disk
        clear();
    }

    if (dynamics)
    {
        work_.reset(new coreWork());
        readProperties();
        readState();
        shifts_ = periodicTransforms(mesh_);
        rotational_ = anyRotates(shifts_);
        if (shifts_.size())
        {
            Info<< "fiberCloud " << name() << ": periodic "
                << (rotational_ ? "transforms" : "translations");
            for (const periodicTransform& T : shifts_)
            {
                Info<< ' ' << T;
            }
            Info<< nl << endl;
        }
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::fiberCloud::~fiberCloud()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fiberCloud::addSegment
(
    const point& centre,
    const label fiberId,
    const label segmentIndex,
    const vector& direction,
    const scalar length,
    const scalar diameter
)
{
    const label celli = mesh_.findCell(centre);
    if (celli < 0)
    {
        return false;
    }

    addParticle
    (
        new fiberSegment
        (
            mesh_, centre, celli, fiberId, segmentIndex,
            direction, length, diameter
        )
    );
    return true;
}


Foam::label Foam::fiberCloud::nFibers() const
{
    labelHashSet ids;
    for (const fiberSegment& p : *this)
    {
        ids.insert(p.fiberId());
    }

    // Fibers are gathered on one processor for their solve, so a fiber is
    // counted once per processor holding part of it; reduce the union
    labelList all(ids.toc());
    Pstream::combineGather(all, ListOps::uniqueEqOp<label>());
    Pstream::combineScatter(all);
    return all.size();
}


Foam::scalar Foam::fiberCloud::totalLength() const
{
    scalar sum = 0;
    for (const fiberSegment& p : *this)
    {
        sum += p.length();
    }
    return returnReduce(sum, sumOp<scalar>());
}


void Foam::fiberCloud::fiberStep
(
    const scalar t0,
    const scalar dt
)
{
    ++totalSteps_;

    double tp = profile_.start();
    gather();
    if (nSteps_ == 0)
    {
        startModels();
        if (orientationInterval_ > 0)
        {
            writeOrientations(t0);
        }
    }
    profile_.stop(fiberProfile::gather, tp);
    if (contact_->active() && work_->verlet)
    {
        tp = profile_.start();
        contactLoads();
        profile_.stop(fiberProfile::contacts, tp);
    }
    step(t0, dt);
    tp = profile_.start();
    if (breakage_->active())
    {
        breakFibers();
    }
    nFibersNow_ = fibers_->nFibers();
    nSegmentsNow_ = fibers_->nSegments();
    profile_.stop(fiberProfile::breakage, tp);
    tp = profile_.start();
    scatter(t0 + dt);
    profile_.stop(fiberProfile::scatter, tp);
    profile_.count(nSegmentsNow_);
    ++nSteps_;
}


void Foam::fiberCloud::evolve(const label nSubCycles)
{
    if (!stepper_)
    {
        FatalErrorInFunction
            << "Cloud " << name() << " was constructed without dynamics"
            << abort(FatalError);
    }

    const Time& runTime = mesh_.time();
    const scalar dt = runTime.deltaTValue();

    // The step starts at the cloud's clock; uninterrupted it equals
    // runTime.value() - deltaT before the increment to the bit, after a
    // restart it is the exact time the time name was rounded from
    const scalar t0 = time_;
    checkClock(runTime.value() - dt, "at the start of the step");

    // nSubCycles equal fiber steps, each sampling the flow at its own
    // start time t0 + k h
    const label nSub = max(nSubCycles, label(1));
    const scalar h = dt/nSub;
    const label removedBefore = nRemoved_;
    for (label k = 0; k < nSub; ++k)
    {
        fiberStep(k == 0 ? t0 : t0 + k*h, h);
    }

    // The clock advances as Time::operator++ advances its value (the sum
    // value + deltaT, reset to 0 next to 0), whatever the sub-steps
    time_ = t0 + dt;
    if (mag(time_) < 10*SMALL*dt)
    {
        time_ = 0;
    }
    lastDeltaT_ = dt;
    ++nEvolve_;
    double tp = profile_.start();

    // The next step after a write rebuilds the neighbour list, as a
    // restart from this time does: both then sum the contact forces in
    // the same order (bit-for-bit restarts)
    if (runTime.writeTime() && work_->verlet)
    {
        work_->verlet->requestRebuild();
    }

    if (orientationInterval_ > 0 && nEvolve_ % orientationInterval_ == 0)
    {
        writeOrientations(time_);
    }
    if (nEvolve_ % logInterval_ == 0)
    {
        const auto now = std::chrono::steady_clock::now();
        const scalar wall =
            std::chrono::duration<double>(now - lastLog_).count()
           /logInterval_;
        lastLog_ = now;
        // (fibers_ is as the step left it: scatter only reads it)
        const scalar maxAngle = maxHingeAngle();
        const scalar left =
            wall*max(0, runTime.endTime().value() - runTime.value())/dt;
        Info<< "fiberCloud " << name() << ": time " << runTime.timeName()
            << ", fibers " << nFibersNow_ - (nRemoved_ - removedBefore)
            << ", segments " << nSegmentsNow_
            << ", contacts " << nContacts_;
        if (wall_->active())
        {
            Info<< " (+ " << nWallContacts_ << " wall)";
        }
        if (work_->verlet)
        {
            Info<< " (neighbour-list builds " << work_->verlet->nBuilds()
                << ")";
        }
        Info<< ", broken hinges " << nBroken_
            << ", max hinge angle " << maxAngle << " rad"
            << ", wall time per step " << wall << " s ("
            << (wall > 0 ? nSub*nSegmentsNow_/wall : 0)
            << " segment-steps/s)";
        if (nSub > 1)
        {
            Info<< " in " << nSub << " sub-cycles";
        }
        Info<< ", estimated time left " << left << " s";
        if (nRemoved_)
        {
            Info<< ", fibers left through outlets " << nRemoved_;
        }
        if (flowProvider_->nOutside())
        {
            Info<< ", flow samples outside the domain so far "
                << flowProvider_->nOutside();
        }
        Info<< endl;
    }
    if (profile_.on())
    {
        profile_.stop(fiberProfile::log, tp);
        if (nEvolve_ % logInterval_ == 0)
        {
            // Since the first step, CPU seconds per step (log: of the
            // steps before this one's line)
            const double n = profile_.steps();
            Info<< "fiberCloud " << name() << ": profile over "
                << profile_.steps() << " steps, CPU s per step:";
            for (int p = 0; p < fiberProfile::nPhases; ++p)
            {
                Info<< ' ' << fiberProfile::name(p) << ' '
                    << profile_.seconds(p)/n;
            }
            Info<< ", total " << profile_.total()/n << "; "
                << profile_.segmentSteps()/max(profile_.total(), VSMALL)
                << " segment-steps per CPU-s" << endl;
        }
    }
}


void Foam::fiberCloud::writeFields() const
{
    Cloud<fiberSegment>::writeFields();
    if (eulerianFields_.size())
    {
        // Computed at the write only: nothing is kept between write times
        fiberEulerianFields::write(*this, eulerianFields_);
    }
    if (!stepper_)
    {
        return;
    }

    // Counters a restart needs (uniform/lagrangian/<cloud>/fiberCloudState),
    // written with full precision
    IOdictionary state
    (
        IOobject
        (
            "fiberCloudState",
            mesh_.time().timeName(),
            "uniform"/cloud::prefix/name(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    state.add("totalSteps", totalSteps_);
    state.add("nextFiberId", nextFiberId_);
    state.add("nBroken", nBroken_);
    state.add("nRemoved", nRemoved_);
    state.add("lRef", lRef_);
    state.add("time", time_);
    state.add("deltaT", lastDeltaT_);
    state.add("timeHex", string(hexClock(time_)));
    const unsigned prec = IOstream::defaultPrecision(17);
    state.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        mesh_.time().writeCompression(),
        true
    );
    IOstream::defaultPrecision(prec);
}


// ************************************************************************* //
