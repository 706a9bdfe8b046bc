/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberCloud.H"
#include "fiberChainMap.H"
#include "fiberCentreSamples.H"
#include "fiberContactManager.H"
#include "fiberProgressLog.H"
#include "fiberOrientationRecords.H"
#include "fiberStepGuard.H"
#include "fiberTimeStepControl.H"
#include "fiberBreakageRecords.H"
#include "fiberEulerianFields.H"
#include "fiberParallel.H"
#include "HashSet.H"
#include "MinMax.H"
#include "hydrodynamicsModel.H"
#include "flowProviderModel.H"
#include "fiberCrossingRecords.H"
#include "integratorModel.H"
#include "bendingModel.H"
#include "contactModel.H"
#include "frictionModel.H"
#include "wallModel.H"
#include "breakageModel.H"
#include "freeSurfaceModel.H"
#include "integrate/FiberStepper.H"
#include "coreVectors.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::fiberCloud::defaultName("fiberCloud");


namespace
{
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


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- A material property that must be > 0: the valid range in the
    //  message (E = 0 would divide by zero in the critical angle)
    scalar positive(const dictionary& dict, const word& key, const char* unit)
    {
        const scalar v = dict.get<scalar>(key);
        if (!(v > 0) || !std::isfinite(v))
        {
            FatalIOErrorInFunction(dict)
                << "Keyword " << key << " in " << dict.name() << " is " << v
                << ": it must be a finite value > 0 " << unit
                << " (valid range (0, inf))" << exit(FatalIOError);
        }
        return v;
    }

    //- The model names of a selection table
    template<class Table>
    wordList coeffsNames(const Table* table)
    {
        wordList names;
        if (table)
        {
            for (const word& m : table->sortedToc())
            {
                names.append(m + "Coeffs");
            }
        }
        return names;
    }

    //- Warn about every keyword of dict not in known (a misspelled
    //  optional keyword is silently ignored otherwise)
    void warnUnknown(const dictionary& dict, const wordList& known)
    {
        for (const entry& e : dict)
        {
            if (!known.found(e.keyword()))
            {
                WarningInFunction
                    << "Unknown keyword " << e.keyword() << " in "
                    << dict.name() << ": ignored. Known here: "
                    << flatOutput(known) << endl;
            }
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberCloud::warnUnknownKeywords(const dictionary& dict) const
{
    warnUnknown
    (
        dict,
        {
            "material", "hydrodynamics", "flowProvider", "integrator",
            "bending", "contact", "friction", "wall", "breakage",
            "logInterval", "orientationInterval", "eulerianFields",
            "profile", "guard", "outletPatches", "crossings", "freeSurface",
            "accuracy", "adjustTimeStepCoeffs", "dataPath"
        }
    );
    warnUnknown(dict.subDict("material"), {"rho", "E", "sigmaU"});
    if (dict.isDict("guard"))
    {
        warnUnknown
        (
            dict.subDict("guard"), {"stop", "velocityFactor", "jumpFraction"}
        );
    }

    // A concern: its model and the coefficients of any model (those of
    // models not selected count as known: tutorials keep several)
    const auto concern = [&dict](const word& name, wordList known)
    {
        if (dict.isDict(name))
        {
            known.append("model");
            warnUnknown(dict.subDict(name), known);
        }
    };
    concern
    (
        "hydrodynamics",
        coeffsNames(hydrodynamicsModel::dictionaryConstructorTablePtr_)
    );
    concern
    (
        "flowProvider",
        coeffsNames(flowProviderModel::dictionaryConstructorTablePtr_)
    );
    wordList integratorKnown
    (
        coeffsNames(integratorModel::dictionaryConstructorTablePtr_)
    );
    integratorKnown.append(word("solver"));
    integratorKnown.append(word("residualTol"));
    concern("integrator", integratorKnown);
    concern("bending", coeffsNames(bendingModel::dictionaryConstructorTablePtr_));
    concern("contact", coeffsNames(contactModel::dictionaryConstructorTablePtr_));
    concern("friction", coeffsNames(frictionModel::dictionaryConstructorTablePtr_));
    concern("wall", coeffsNames(wallModel::dictionaryConstructorTablePtr_));
    concern("breakage", coeffsNames(breakageModel::dictionaryConstructorTablePtr_));
    concern
    (
        "freeSurface",
        coeffsNames(freeSurfaceModel::dictionaryConstructorTablePtr_)
    );
}


void Foam::fiberCloud::readMaterial(const dictionary& mat)
{
    // rho > 0: eta = rho nu must not vanish (singular chain system)
    rho_ = mat.getCheck<scalar>("rho", scalarMinMax(VSMALL, GREAT));
    E_ = positive(mat, "E", "[Pa]");
    sigmaU_ = positive(mat, "sigmaU", "[Pa]");
    Info<< "    material: rho " << rho_ << " kg/m^3, E " << E_
        << " Pa, sigmaU " << sigmaU_ << " Pa" << nl;
}


void Foam::fiberCloud::applyAccuracyPreset(dictionary& dict)
{
    // The presets come from the trade study (docs/tradeStudy.md "Presets"):
    // AB2, implicit bending, the strain per step and the interpolation
    presetStrain_ = 0;
    if (!dict.found("accuracy"))
    {
        return;
    }
    const word preset(dict.get<word>("accuracy"));
    word interp("cellPoint");
    if (preset == "fast")
    {
        presetStrain_ = 0.05;
        interp = "cellCentreGradient";
    }
    else if (preset == "balanced")
    {
        presetStrain_ = 0.01;
    }
    else if (preset == "accurate")
    {
        presetStrain_ = 0.0025;
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "accuracy " << preset << ": not a preset; use fast, balanced"
            << " or accurate (docs/tradeStudy.md \"Presets\")"
            << exit(FatalIOError);
    }
    if (!dict.found("integrator"))
    {
        dict.subDictOrAdd("integrator").add("model", word("adamsBashforth2"));
    }
    if
    (
        dict.isDict("bending")
     && dict.subDict("bending").getOrDefault<word>("model", "") == "linearHinge"
    )
    {
        // (an explicit keyword wins, silently: add() would warn)
        dictionary& c = dict.subDict("bending").subDictOrAdd("linearHingeCoeffs");
        if (!c.found("implicit"))
        {
            c.add("implicit", true);
        }
    }
    const word provider(dict.subDict("flowProvider").get<word>("model"));
    if (provider != "analytic")
    {
        dictionary& c =
            dict.subDict("flowProvider").subDictOrAdd(provider + "Coeffs");
        if (!c.found("interpolation"))
        {
            c.add("interpolation", interp);
        }
    }
    dict.subDictOrAdd("adjustTimeStepCoeffs").add("maxStrain", presetStrain_, false);
    Info<< "    accuracy " << preset << ": defaults (where no keyword is given)"
        << " integrator adamsBashforth2, implicit bending, interpolation "
        << interp << ", strain per step <= " << presetStrain_ << nl;
}


void Foam::fiberCloud::checkPresetStep() const
{
    const scalar strain = guard_->shearRateRef()*mesh_.time().deltaTValue();
    if (presetStrain_ > 0 && strain > presetStrain_*(1 + 1e-9))
    {
        WarningInFunction
            << "Cloud " << name() << ": deltaT " << mesh_.time().deltaTValue()
            << " s is a strain of " << strain << " per step at the sampled"
            << " shear rate " << guard_->shearRateRef() << " 1/s, above the"
            << " accuracy preset's " << presetStrain_ << ": the preset's"
            << " error (docs/tradeStudy.md \"Presets\") is not reached. Use"
            << " deltaT <= " << presetStrain_/guard_->shearRateRef()
            << " s, or adjustTimeStep yes (fiberFoam)" << endl;
    }
}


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
    applyAccuracyPreset(properties_());
    const dictionary& dict = properties_();
    Info<< "Reading " << dict.name() << nl;

    warnUnknownKeywords(dict);
    readMaterial(dict.subDict("material"));

    hydrodynamics_ = hydrodynamicsModel::New(dict);
    fiberParallel::checkFlowCase(dict, mesh_);  // parallel hook (fiberParallel.H)
    flowProvider_ = flowProviderModel::New(dict, mesh_, rho_);
    integrator_ = integratorModel::New(dict);
    bending_ = bendingModel::New(dict);
    contact_ = contactModel::New(dict, rho_);
    friction_ = frictionModel::New(dict);
    wall_ = wallModel::New(dict, mesh_);
    breakage_ = breakageModel::New(dict);
    freeSurface_ = freeSurfaceModel::New(dict);
    freeSurface_->start(dict, flowProvider_());
    if (!contact_->active() && (friction_->active() || wall_->active()))
    {
        FatalIOErrorInFunction(dict)
            << (friction_->active() ? "friction" : "wall")
            << " acts through the contact law: it needs an active contact"
            << " model (contact { model excludedVolume; ... })"
            << exit(FatalIOError);
    }

    const label logInterval =
        dict.getCheckOrDefault<label>("logInterval", 100, labelMinMax::ge(1));
    const label orientationInterval = dict.getCheckOrDefault<label>
    (
        "orientationInterval", 0, labelMinMax::ge(0)
    );
    eulerianFields_ = fiberEulerianFields::select(dict);
    profile_.enable(dict.getOrDefault<bool>("profile", false));
    {
        const word path(dict.getOrDefault<word>("dataPath", "persistent"));
        if (path != "persistent" && path != "particles")
        {
            FatalIOErrorInFunction(dict)
                << "dataPath " << path << ": expected persistent (the"
                << " fibers kept between steps, the default) or particles"
                << " (every step gathers and tracks every particle)"
                << exit(FatalIOError);
        }
        persistent_ = path == "persistent";
    }
    Info<< "    logInterval " << logInterval << ", orientationInterval "
        << orientationInterval << ", eulerianFields "
        << flatOutput(eulerianFields_)
        << (profile_.on() ? ", profile on" : "")
        << ", dataPath " << (persistent_ ? "persistent" : "particles")
        << nl << endl;
    log_.reset(new fiberProgressLog(name(), logInterval));
    orientations_.reset
    (
        new fiberOrientationRecords(mesh_.time(), name(), orientationInterval)
    );
    breakageRecords_.reset(new fiberBreakageRecords(mesh_.time(), name()));

    guard_.reset(new fiberStepGuard(dict, name()));
    dtControl_.reset(new fiberTimeStepControl(dict));
    makeStepper();
}


void Foam::fiberCloud::makeStepper()
{
    // 2-D mesh (one cell thick, empty patches): the planar mode of the
    // chain solve (docs/model.md "2-D planar mode")
    fiberCore::StepperSettings settings =
        integrator_->settings(bending_->settings());
    settings.planar = fiberChainMap::planarMode(mesh_);
    if (settings.planar.on())
    {
        Info<< "fiberCloud " << name() << ": 2-D mesh (empty direction "
            << toFoam(settings.planar.n) << "): planar mode, forces in the"
            << " plane, moments and angular velocities along its normal,"
            << " contact normals in the plane" << nl << endl;
    }
    else if (mesh_.nSolutionD() < 2)
    {
        WarningInFunction
            << "Cloud " << name() << ": the mesh has " << mesh_.nSolutionD()
            << " solution direction(s): no planar mode (it needs exactly"
            << " one empty direction); the fibers move in 3-D with their"
            << " centres held in the mesh's empty directions" << endl;
    }
    stepper_.reset
    (
        new fiberCore::FiberStepper(hydrodynamics_->core(), settings, 16)
    );
}


void Foam::fiberCloud::start()
{
    map_.reset(new fiberChainMap(mesh_, persistent_));
    const List<periodicTransform>& shifts = map_->shifts();
    if (shifts.size())
    {
        Info<< "fiberCloud " << name() << ": periodic "
            << (map_->rotational() ? "transforms" : "translations");
        for (const periodicTransform& T : shifts)
        {
            Info<< ' ' << T;
        }
        Info<< nl << endl;
    }

    crossings_.reset
    (
        new fiberCrossingRecords
        (
            mesh_, name(), properties_(), *flowProvider_, state_.time()
        )
    );
    map_->setOutlets(crossings_->isOutlet());
    Info<< endl;

    // parallel hook (fiberParallel.H): the checks (before a gather meets a
    // fiber cut by the decomposition), the global next fiber id
    state_.nextFiberId() = fiberParallel::start
    (
        *this, properties_(), contact_->active(), state_.nextFiberId(),
        map_->persistent()
    );
    map_->gather(*this, E_, sigmaU_, state_.nextFiberId());
    contacts_.reset
    (
        new fiberContactManager(name(), *contact_, *friction_, *wall_)
    );
    if (contact_->active())
    {
        contactViscosity();
    }
    contacts_->start
    (
        map_->fibers(), state_.lRef(), state_.LRef(), state_.etaRef(), shifts,
        map_->rotational()
    );
    guard_->start
    (
        *map_, *flowProvider_, hydrodynamics_->core(),
        stepper_->integrator(), *bending_, *contact_,
        state_.time(), mesh_.time().deltaTValue()
    );
    checkPresetStep();
    lengthStart_ = totalLength();
    if (map_->planar().on())
    {
        // Contact (and wall) normals in the plane, after the contact law
        // was set up
        contact_->setPlanar(map_->planar());
    }
    if (orientations_->on())
    {
        // parallel hook (fiberParallel.H): all fibers on the master
        orientations_->write
        (
            fiberParallel::gathered(map_->fibers()), state_.time()
        );
    }
}


void Foam::fiberCloud::contactViscosity()
{
    // The flow's dynamic viscosity at every segment centre
    scalarMinMax range;
    scalar sum = 0;
    label n = 0;
    forEachFiberCentreSamples
    (
        *map_, *flowProvider_, state_.time(),
        [&]
        (
            const int,
            const std::vector<fiberCore::Vector3>&,
            const std::vector<fiberCore::FlowSample>& s
        )
        {
            for (const fiberCore::FlowSample& si : s)
            {
                range.add(si.eta);
                sum += si.eta;
            }
            n += label(s.size());
        }
    );
    reduce(range, minMaxOp<scalar>());
    reduce(sum, sumOp<scalar>());
    reduce(n, sumOp<label>());
    if (n == 0)
    {
        return;
    }

    // The reference: the matrix's (two phases: the polymer phase's) eta
    // at shearRateRef where the provider can tell, else the mean on the
    // fibers; fixed at the first start (a restart keeps it, so its
    // contact law is the uninterrupted run's)
    word model;
    const scalar atRef =
        flowProvider_->matrixViscosity(contact_->shearRateRef(), model);
    if (state_.etaRef() <= 0)
    {
        state_.etaRef() = atRef > 0 ? atRef : sum/n;
    }
    const scalar given = contact_->etaGiven();
    const std::string how = given > 0 ? "rho nu of its coefficients"
      : atRef > 0 ? "the flow's " + model + " at shearRateRef "
        + Foam::name(contact_->shearRateRef()) + " 1/s"
      : "the flow's mean on the fibers";
    Info<< "fiberCloud " << name() << ": flow viscosity on the fibers "
        << range.min() << " .. " << range.max() << " Pa s, mean " << sum/n
        << "; the contact law uses "
        << (given > 0 ? given : state_.etaRef()) << " Pa s (" << how.c_str()
        << ")" << nl << endl;
    if (given > 0 && (given < 0.5*range.min() || given > 2*range.max()))
    {
        WarningInFunction
            << "Cloud " << name() << ": the contact law's viscosity rho nu = "
            << given << " Pa s (contact/<model>Coeffs/nu) lies outside the"
            << " flow's " << range.min() << " .. " << range.max()
            << " Pa s on the fibers by more than a factor 2: its force scale"
            << " Aev does not match the drag. Remove nu to take the flow's"
            << endl;
    }
}


void Foam::fiberCloud::contactLoads(const scalar dt)
{
    contacts_->updateFamilies
    (
        map_->fibers(), map_->family(), map_->familyIndex()
    );
    contacts_->computeLoads
    (
        map_->fibers(), map_->family(), map_->familyIndex(), dt
    );
    guard_->checkOverlap(map_->fibers(), *contact_, state_.time());
    contacts_->reportLargest(map_->fibers(), state_.time());
    if (dtControl_->active())
    {
        dtControl_->contactLoad(contact_->largest().fN, guard_->forceBound());
    }
}


void Foam::fiberCloud::adjustTimeStep()
{
    if (!dtControl_)
    {
        FatalErrorInFunction
            << "Cloud " << name() << " was constructed without dynamics"
            << abort(FatalError);
    }
    dtControl_->activate(contact_->active());
    Info<< "fiberCloud " << name() << ": adjustTimeStep: deltaT from the"
        << " fibers' rotation, hinge-angle change"
        << (contact_->active() ? ", displacement and contact load" : "")
        << " per step (adjustTimeStepCoeffs; docs/model.md \"Adaptive time"
        << " stepping\")" << nl << endl;
}


Foam::scalar Foam::fiberCloud::nextDeltaT(const scalar dtMax)
{
    // parallel hook (fiberParallel.H): one step for all processors
    return fiberParallel::minimum
    (
        dtControl_->nextDeltaT
        (
            state_.lastDeltaT(), min(dtMax, 0.5*guard_->explicitLimit())
        )
    );
}


void Foam::fiberCloud::step(const scalar t0, const scalar dt)
{
    fiberCore::FiberSet& all = map_->fibers();
    const fiberCore::SegmentLoads* loads = contacts_->loads();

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

    for (int o = 0; o < all.nFibers(); ++o)
    {
        const int f = map_->fiberInOrder(o);
        const int k0 = all.segBegin(f);
        const int h0 = all.hingeBegin(f);

        // The flow provider's point location starts at this fiber's cell;
        // per-segment interpolation (cellCentreGradient) uses all its cells
        const double tSet = profile_.on() ? fiberProfile::ticks() : 0;
        flowProvider_->setFiber
        (
            map_->cells(f), &all.x[h0], &all.p[k0], &all.l[k0]
        );
        if (profile_.on())
        {
            tSample += fiberProfile::ticks() - tSet;
        }
        if (dtControl_->active())
        {
            dtControl_->beforeFiber(all, f);
        }
        const fiberCore::SolveStatus st = fiberParallel::stepFiber  // hook
            (*stepper_, all, f, flow, t0, dt, loads, flowProvider_());
        if (dtControl_->active())
        {
            dtControl_->afterFiber(all, f);
            dtControl_->flowRate(stepper_->samples());
        }

        const int N = all.nSegments(f);
        bool finite = st.ok();
        for (int i = 0; finite && i <= N; ++i)
        {
            finite = all.x[h0 + i].allFinite()
                && (i == N || all.p[k0 + i].allFinite());
        }
        if (!finite)
        {
            stopOnFailure(f, st, t0, dt);
        }
        guard_->checkFiber(all, f, *stepper_, t0, dt);
        if (freeSurface_->active())
        {
            // The free surface at the fiber's time, after its step
            const scalar moved = freeSurface_->constrain
            (
                all, f, map_->cells(f), *flowProvider_, t0 + dt
            );
            if (moved > 0)
            {
                ++nProjected_;
                maxProjection_ = max(maxProjection_, moved);
                map_->moved(f);
            }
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


void Foam::fiberCloud::stopOnFailure
(
    const int f,
    const fiberCore::SolveStatus& st,
    const scalar t0,
    const scalar dt
) const
{
    const fiberCore::FiberSet& all = map_->fibers();
    const fiberCore::FiberMaterial& m = all.material[f];
    FatalErrorInFunction
        << "Fiber " << all.id[f] << " (" << all.nSegments(f)
        << " segments, d " << m.d << " m) of cloud " << name()
        << ", step from time " << t0 << " by deltaT " << dt << ": "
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
    else if (st.code == fiberCore::SolveCode::notConverged)
    {
        FatalError
            << "integrator bdf2Coeffs tolerance or maxIterations (after "
            << st.iterations << " iterations the change was "
            << st.iterationChange << " rad), or deltaT " << dt;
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


void Foam::fiberCloud::breakFibers(const scalar t)
{
    fiberCore::FiberSet& all = map_->fibers();
    const long firstNew = all.nextId;
    if (contacts_->active())
    {
        contacts_->beforeBreakage(all, map_->family(), map_->familyIndex());
    }
    std::vector<fiberCore::HingeCut> cuts;
    const label nCuts =
        breakage_->breakAndRecord(all, state_.totalSteps(), cuts);
    // parallel hook (fiberParallel.H): ids unique over processors, the
    // cut records of all processors on the master
    const label nAll = fiberParallel::afterBreakage(all, firstNew, nCuts, cuts);
    state_.nextFiberId() = all.nextId;
    if (nAll == 0)
    {
        return;
    }
    state_.nBroken() += nCuts;
    breakageRecords_->write(cuts, t);
    if (nCuts == 0)
    {
        return;
    }
    map_->forgetOrder();
    if (contacts_->active())
    {
        contacts_->joinFamilies
        (
            all, firstNew, map_->family(), map_->familyIndex()
        );
    }
}


void Foam::fiberCloud::fiberStep(const scalar t0, const scalar dt)
{
    ++state_.totalSteps();

    double tp = profile_.start();
    map_->gather(*this, E_, sigmaU_, state_.nextFiberId());
    // The step of the AB2 history (variable-step coefficients when the
    // solver's step or the sub-cycle changes; restored at a restart)
    std::fill
    (
        map_->fibers().dtHist.begin(), map_->fibers().dtHist.end(),
        state_.lastFiberDeltaT()
    );
    crossings_->beforeStep(map_->fibers());
    profile_.stop(fiberProfile::gather, tp);
    if (contacts_->active())
    {
        tp = profile_.start();
        wall_->moveTo(t0);
        contactLoads(dt);
        profile_.stop(fiberProfile::contacts, tp);
    }
    step(t0, dt);
    state_.lastFiberDeltaT() = dt;
    tp = profile_.start();
    if (breakage_->active())
    {
        breakFibers(t0 + dt);
    }
    nFibersNow_ = map_->fibers().nFibers();
    nSegmentsNow_ = map_->fibers().nSegments();
    profile_.stop(fiberProfile::breakage, tp);
    tp = profile_.start();
    state_.nRemoved() += map_->scatter(*this, lengthOut_);
    crossings_->afterStep
    (
        // parallel hook (fiberParallel.H): the exits on the master
        map_->fibers(), fiberParallel::gatheredExits(map_->exits()), t0 + dt
    );
    for (const label id : map_->parked())
    {
        if (everParked_.insert(id) && everParked_.size() == 1)
        {
            WarningInFunction
                << "Cloud " << name() << ", time " << t0 + dt << ": fiber "
                << id << " has a segment parked beyond a boundary that is"
                << " no outlet (status " << label(statusBeyondWall)
                << "; outlets: outletPatches). It stays in the cloud, not"
                << " counted as left; the progress line and the final line"
                << " count such fibers (warned once)" << endl;
        }
    }
    profile_.stop(fiberProfile::scatter, tp);
    profile_.count(nSegmentsNow_);
}


void Foam::fiberCloud::report(const label nSub, const label removedBefore)
{
    if (orientations_->due(state_.nEvolve()))
    {
        // parallel hook (fiberParallel.H): all fibers on the master
        orientations_->write
        (
            fiberParallel::gathered(map_->fibers()), state_.time()
        );
    }
    if (log_->due(state_.nEvolve()))
    {
        // (the fibers are as the step left them: scatter only reads them)
        fiberProgressLog::counts c;
        c.nFibers = nFibersNow_ - (state_.nRemoved() - removedBefore);
        c.nSegments = nSegmentsNow_;
        c.nContacts = contacts_->nContacts();
        c.nFiberContacts = contacts_->nFiberContacts();
        c.nWallContacts = wall_->active() ? contacts_->nWallContacts() : -1;
        c.nListBuilds = contacts_->nBuilds();
        c.nBroken = state_.nBroken();
        c.maxHingeAngle = map_->maxHingeAngle();
        c.nSubCycles = nSub;
        c.nRemoved = state_.nRemoved();
        c.nOutside = flowProvider_->nOutside();
        c.nParked = label(map_->parked().size());
        c.nEverParked = everParked_.size();
        fiberParallel::reduceCounts(c);  // parallel hook (fiberParallel.H)
        log_->write(mesh_.time(), c);
    }
}


void Foam::fiberCloud::reportGasPhase() const
{
    if (!flowProvider_->twoPhase())
    {
        return;
    }
    label nSeg = 0;
    labelHashSet fibers;
    for (const fiberSegment& s : *this)
    {
        if
        (
            s.status() < statusOutlet
         && flowProvider_->matrixFraction(s.cell()) < 0.5
        )
        {
            ++nSeg;
            fibers.insert(s.fiberId());
        }
    }
    reduce(nSeg, sumOp<label>());
    const label nFib = returnReduce(fibers.size(), sumOp<label>());
    if (nSeg == 0)
    {
        return;
    }
    const word alpha1(flowProvider_->matrixFractionName());
    const std::string counts
    (
        std::to_string(nSeg) + (nSeg == 1 ? " segment" : " segments")
      + " of " + std::to_string(nFib) + (nFib == 1 ? " fiber" : " fibers")
    );
    if (!gasWarned_)
    {
        gasWarned_ = true;
        WarningInFunction
            << "Cloud " << name() << ", time " << mesh_.time().timeName()
            << ": " << counts.c_str() << " in the gas phase (" << alpha1
            << " < 0.5 in their cells). They move as tracers of the gas"
            << " velocity, with no gravity and no inertia: their results are"
            << " not those of fibers in a real free-surface flow"
            << " (docs/model.md \"Fibers in the gas phase\"). Counted in"
            << " the log at each write (warned once)" << endl;
    }
    else
    {
        Info<< "fiberCloud " << name() << ", time "
            << mesh_.time().timeName() << ": " << counts.c_str()
            << " in the gas phase (" << alpha1 << " < 0.5), moving as"
            << " tracers of the gas" << endl;
    }
}


void Foam::fiberCloud::checkFreeSurface() const
{
    if (!freeSurface_->active())
    {
        return;
    }
    const scalar t = state_.time();
    const scalar tol = 1e-9;        // roundoff of the tracked centres
    scalar aMin = GREAT;
    point worstAt(Zero);
    label worstId = -1;
    label nSeg = 0;
    label nBad = 0;
    for (const fiberSegment& s : *this)
    {
        if (s.status() >= statusOutlet)
        {
            continue;
        }
        vector g;
        const scalar a =
            flowProvider_->matrixFractionAt(s.position(), s.cell(), t, g);
        ++nSeg;
        if (a < aMin)
        {
            aMin = a;
            worstAt = s.position();
            worstId = s.fiberId();
        }
        nBad += (a < freeSurfaceModel::alphaFree - tol);
    }
    reduce(nSeg, sumOp<label>());
    reduce(nBad, sumOp<label>());
    reduce(aMin, minOp<scalar>());
    const word alpha1(flowProvider_->matrixFractionName());
    if (nBad)
    {
        FatalErrorInFunction
            << "Cloud " << name() << ", time " << mesh_.time().timeName()
            << ": " << nBad << " segment centres at " << alpha1 << " < 0.5"
            << " with the free-surface rule on (lowest " << aMin
            << ", fiber " << worstId << " at " << worstAt << "): the rule"
            << " failed (docs/model.md \"Fibers at a free surface\")"
            << exit(FatalError);
    }
    Info<< "fiberCloud " << name() << ", time " << mesh_.time().timeName()
        << ": free surface " << alpha1 << " = 0.5: " << nSeg
        << " segment centres, lowest " << alpha1 << " "
        << (nSeg ? aMin : scalar(1)) << "; " << nProjected_
        << " fiber steps projected back since the last write (largest "
        << maxProjection_ << " m)" << endl;
    nProjected_ = 0;
    maxProjection_ = 0;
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
    // (a run from a time whose write is incomplete stops first)
    Cloud<fiberSegment>
    (
        readFields && dynamics
      ? fiberCloudState::checkComplete(mesh, cloudName) : mesh,
        cloudName,
        false
    ),
    mesh_(mesh),
    rho_(0),
    E_(0),
    sigmaU_(0),
    state_(mesh, cloudName),
    lengthStart_(0),
    lengthOut_(0),
    presetStrain_(0),
    nFibersNow_(0),
    nSegmentsNow_(0),
    persistent_(true),
    gasWarned_(false),
    nProjected_(0),
    maxProjection_(0)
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
        readProperties();
        state_.read();
        start();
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
    const scalar t0 = state_.time();
    state_.checkClock(runTime.value() - dt, "at the start of the step");
    guard_->checkTimeStep(dt);

    // nSubCycles equal fiber steps, each sampling the flow at its own
    // start time t0 + k h
    const label nSub = max(nSubCycles, label(1));
    const scalar h = dt/nSub;
    const label removedBefore = state_.nRemoved();
    for (label k = 0; k < nSub; ++k)
    {
        fiberStep(k == 0 ? t0 : t0 + k*h, h);
    }
    state_.advance(t0, dt);
    const double tp = profile_.start();

    // The next step after a write rebuilds the neighbour list and reads
    // the fibers from the particles, as a restart from this time does
    // (bit-for-bit restarts)
    if (runTime.writeTime())
    {
        contacts_->requestRebuild();
        map_->syncParticles();
    }
    report(nSub, removedBefore);
    if (profile_.on())
    {
        profile_.stop(fiberProfile::log, tp);
        if (log_->due(state_.nEvolve()))
        {
            log_->write(profile_);
            Info<< "fiberCloud " << name() << ": data path "
                << (map_->persistent() ? "persistent" : "particles")
                << ": segment cell walks " << map_->nWalks()
                << ", findCell fallbacks " << map_->nFallbacks()
                << ", fiber steps on the particle path "
                << map_->nParticleSteps() << ", particle syncs "
                << map_->nSyncs() << endl;
        }
    }
}


void Foam::fiberCloud::writeSummary()
{
    if (!crossings_)
    {
        return;
    }
    // parallel hook (fiberParallel.H): the sums over processors
    Info<< "fiberCloud " << name() << ": fibers left through outlets "
        << fiberParallel::sum(state_.nRemoved()) << ", ";
    crossings_->writeCounts(Info);
    Info<< " (this run); fibers parked beyond boundaries that are no"
        << " outlets " << fiberParallel::sum(label(map_->parked().size()))
        << " now, " << fiberParallel::sum(everParked_.size())
        << " in this run" << endl;
}


void Foam::fiberCloud::writeFields() const
{
    if (stepper_)
    {
        // The particles hold the fibers' state (a write the cloud was not
        // told of in evolve, e.g. at the end of a run)
        map_->syncParticles();

        // Nothing wrong is written: the invariants first (a stop here
        // leaves this time without its completion marker)
        guard_->checkInvariants
        (
            *this, map_->shifts(), map_->planar(), lengthStart_, lengthOut_
        );
        checkFreeSurface();
        reportGasPhase();
    }
    Cloud<fiberSegment>::writeFields();
    if (eulerianFields_.size())
    {
        // Computed at the write only: nothing is kept between write times
        fiberEulerianFields::write(*this, eulerianFields_);
    }
    if (stepper_)
    {
        // Counters a restart needs, with full precision, then the marker
        // of a complete write
        state_.write();
        state_.writeMarker();
    }
}


// ************************************************************************* //
