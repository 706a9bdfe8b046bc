/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberContactManager.H"
#include <algorithm>
#include "contactModel.H"
#include "fiberParallel.H"
#include "frictionModel.H"
#include "wallModel.H"
#include "neighbour/SplitFamily.H"
#include <map>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberContactManager::fiberContactManager
(
    const word& cloudName,
    contactModel& contact,
    frictionModel& friction,
    wallModel& wall
)
:
    cloudName_(cloudName),
    contact_(contact),
    friction_(friction),
    wall_(wall),
    inOrder_(true),
    noHalo_(false),
    nCross_(0),
    nCrossSteps_(0),
    largestFiber_{-1, -1},
    nContacts_(0),
    nFiberContacts_(0),
    nWallContacts_(0),
    maxLoad_(0),
    reportedLoad_(0),
    nExcluded_(1),
    cutoff_(0),
    aMax_(0),
    lMax_(0),
    nSteps_(0),
    dumpInterval_(0),
    affine_(true),
    lastDt_(0)
{}


Foam::fiberContactManager::~fiberContactManager()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

fiberCore::PeriodicBox Foam::fiberContactManager::periodicBox
(
    const UList<periodicTransform>& shifts,
    const bool rotational
) const
{
    if (rotational)
    {
        // The neighbour search is periodic by translations only
        FatalErrorInFunction
            << "Cloud " << cloudName_ << ": contacts on a mesh with a"
            << " rotational cyclic patch pair are not supported (pairs"
            << " across it would not be found): switch the contact model off"
            << exit(FatalError);
    }
    // The axis-aligned translations set the box; the others must be their
    // compositions (two periodic directions: the map lists the diagonal
    // sums too), which the box's minimum image already covers
    fiberCore::PeriodicBox box;
    for (const periodicTransform& T : shifts)
    {
        const vector& s = T.s;
        const direction k = findMax(cmptMag(s));
        if (mag(s) - mag(s[k]) <= 1e-9*mag(s))
        {
            // parallel hook (fiberParallel.H): the period from the
            // patches' points, the same on every processor and in serial
            const scalar span = fiberParallel::periodicSpan(k);
            box.periodic[k] = true;
            box.length[k] = span > 0 ? span : mag(s);
        }
    }
    for (const periodicTransform& T : shifts)
    {
        const vector& s = T.s;
        bool composed = true;
        for (direction k = 0; k < vector::nComponents; ++k)
        {
            composed = composed
             && (
                    mag(s[k]) <= 1e-9*mag(s)
                 || (
                        box.periodic[k]
                     && mag(mag(s[k]) - box.length[k]) <= 1e-9*mag(s)
                    )
                );
        }
        if (!composed)
        {
            FatalErrorInFunction
                << "Cloud " << cloudName_ << ": contacts across the cyclic"
                << " translation " << s << " (not along an axis) are not"
                << " supported" << exit(FatalError);
        }
    }
    return box;
}


Foam::scalar Foam::fiberContactManager::autoSkin
(
    const fiberCore::FiberSet& all,
    const scalar dt
) const
{
    // The largest end displacement of one step at the last step's rates,
    // relative to the fitted linear flow when the list follows it (zero
    // flow otherwise)
    const fiberCore::VerletList::LinearFlow flow =
        affine_ ? flow_ : fiberCore::VerletList::LinearFlow();
    scalar u2 = 0;
    for (std::size_t k = 0; k < own_.size() && k < all.v.size(); ++k)
    {
        const fiberCore::Segment& s = own_[k];
        const fiberCore::Vector3 v0 = all.v[k] - flow.u0 - flow.G*s.x0;
        const fiberCore::Vector3 v1 =
            all.v[k] + all.w[k].cross(s.l*s.p) - flow.u0 - flow.G*s.end();
        u2 = max(u2, scalar(max(v0.squaredNorm(), v1.squaredNorm())));
    }
    // The affine approach: sigma(F)^2 >= 1 - rho t to first order (rho
    // the Gershgorin rate of G + G^T), so the reuse limit shrinks by
    // (c + s) rho dt/4 per step, an extra displacement of that much
    const fiberCore::Matrix3 S = flow.G + flow.G.transpose();
    scalar rho = 0;
    for (int i = 0; i < 3; ++i)
    {
        // (sum_{j != i} |S_ij| - S_ii, minus the Gershgorin bound)
        const scalar off = S.row(i).cwiseAbs().sum() - std::abs(S(i, i));
        rho = max(rho, off - scalar(S(i, i)));
    }
    const scalar sMax = min
    (
        2*cutoff_,
        scalar(fiberCore::VerletList::largestSkin(cutoff_, lMax_, box_))
    );
    const scalar delta =
        dt*(std::sqrt(u2) + 0.25*(cutoff_ + verlet_->skin())*rho);
    return fiberCore::VerletList::optimalSkin
    (
        cutoff_, lMax_, delta, contact_.skinCostRatio(), 0.1*aMax_, sMax
    );
}


void Foam::fiberContactManager::readTestHooks()
{
    const char* dump = std::getenv("FIBERFOAM_NEIGHBOUR_DUMP");
    if (dump && *dump)
    {
        std::istringstream is(dump);
        long n = 0;
        is >> n >> dumpDir_;
        if (n < 1 || dumpDir_.empty())
        {
            FatalErrorInFunction
                << "FIBERFOAM_NEIGHBOUR_DUMP=\"" << dump << "\": expected"
                << " \"<interval> <directory>\"" << exit(FatalError);
        }
        dumpInterval_ = label(n);
        mkDir(fileName(dumpDir_));
        Info<< "fiberCloud " << cloudName_ << ": test hook: neighbour pairs"
            << " written every " << dumpInterval_ << " steps to "
            << dumpDir_ << endl;
    }
    const char* noUnwrap = std::getenv("FIBERFOAM_NEIGHBOUR_NOUNWRAP");
    if (noUnwrap && std::string(noUnwrap) == "1")
    {
        verlet_->unwrapImages(false);
        Info<< "fiberCloud " << cloudName_ << ": benchmark hook: a wrap"
            << " through a cyclic face rebuilds the neighbour list" << endl;
    }
    const char* noAffine = std::getenv("FIBERFOAM_NEIGHBOUR_NOAFFINE");
    if (noAffine && std::string(noAffine) == "1")
    {
        affine_ = false;
        Info<< "fiberCloud " << cloudName_ << ": benchmark hook: the"
            << " neighbour list's rebuild test ignores the affine flow"
            << endl;
    }
    else
    {
        Info<< "fiberCloud " << cloudName_ << ": the neighbour list is"
            << " reused while the segments' motion relative to the fitted"
            << " linear flow allows (docs/core-contact.md section 10)" << endl;
    }
    const char* noHalo = std::getenv("FIBERFOAM_NO_HALO");
    if (noHalo && std::string(noHalo) == "1" && Pstream::parRun())
    {
        noHalo_ = true;
        WarningInFunction
            << "Cloud " << cloudName_ << ": test hook FIBERFOAM_NO_HALO=1:"
            << " no halo segments; contacts across processors WILL be"
            << " missed" << endl;
    }
    const char* freeze = std::getenv("FIBERFOAM_NEIGHBOUR_FREEZE");
    if (freeze && std::string(freeze) == "1")
    {
        verlet_->freeze(true);
        WarningInFunction
            << "Cloud " << cloudName_ << ": test hook"
            << " FIBERFOAM_NEIGHBOUR_FREEZE=1: the neighbour list is never"
            << " rebuilt after its first build; contacts WILL be missed"
            << endl;
    }
}


void Foam::fiberContactManager::dumpNeighbours(const bool rebuilt) const
{
    std::ostringstream name;
    name << dumpDir_ << "/step" << std::setw(6) << std::setfill('0')
        << nSteps_ << (Pstream::parRun() ? ".p" + std::to_string(Pstream::myProcNo()) : "")
        << ".dat";
    std::ofstream os(name.str());
    os << std::setprecision(17);
    os << "# step " << nSteps_ << " rebuilt " << int(rebuilt) << " builds "
        << verlet_->nBuilds() << " wraps " << verlet_->nWraps()
        << " skin " << verlet_->skin() << " cutoff " << cutoff_
        << " nExcluded " << nExcluded_ << nl;
    os << "# box";
    for (int d = 0; d < 3; ++d)
    {
        os << ' ' << int(box_.periodic[d]) << ' ' << box_.length[d];
    }
    os << nl << "# segments " << segments_.size()
        << ": fiber index x0 y0 z0 x1 y1 z1" << nl;
    for (std::size_t k = 0; k < segments_.size(); ++k)
    {
        const fiberCore::Segment& s = segments_[k];
        const fiberCore::Vector3 e = s.end();
        os << ids_[k].fiber << ' ' << ids_[k].index << ' ' << s.x0[0] << ' '
            << s.x0[1] << ' ' << s.x0[2] << ' ' << e[0] << ' ' << e[1] << ' '
            << e[2] << nl;
    }
    std::vector<fiberCore::NeighbourPair> inCutoff;
    verlet_->contactPairs(segments_, inCutoff);
    os << "# pairs " << inCutoff.size() << ": i j shift" << nl;
    for (const fiberCore::NeighbourPair& p : inCutoff)
    {
        os << p.i << ' ' << p.j << ' ' << p.shift[0] << ' ' << p.shift[1]
            << ' ' << p.shift[2] << nl;
    }
}


void Foam::fiberContactManager::logStart
(
    const label nEx,
    const scalar lRef,
    const scalar etaRef
) const
{
    const fiberCore::ContactParameters& par = contact_.parameters();
    const scalar cutoff = cutoff_;
    const scalar aMax = aMax_;
    const scalar lMax = lMax_;
    Info<< "fiberCloud " << cloudName_ << ": contact Aev " << par.ev.Aev
        << " N, Bev " << par.ev.Bev << ", cutoff " << par.ev.hCut
        << " (axis distance " << cutoff << " m), skin ";
    if (contact_.skinAuto())
    {
        Info<< "auto (the cost rule, beta " << contact_.skinCostRatio()
            << ", within " << 0.1*aMax << " .. "
            << min(2*cutoff, scalar(fiberCore::VerletList::largestSkin(cutoff, lMax, box_)))
            << " m)";
    }
    else
    {
        Info<< contact_.skin(aMax) << " m";
    }
    Info<< ", nExcluded " << nEx << ", lRef "
        << lRef << " m, eta "
        << (contact_.etaGiven() > 0 ? contact_.etaGiven() : etaRef)
        << " Pa s; overlap at 10 Aev: "
        << par.ev.overlapUnderLoad(10*par.ev.Aev, aMax) << " m" << nl
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberContactManager::start
(
    const fiberCore::FiberSet& all,
    scalar& lRef,
    scalar& LRef,
    const scalar etaRef,
    const UList<periodicTransform>& shifts,
    const bool rotational
)
{
    // (an empty cloud never gains fibers: no neighbour list needed; in a
    // parallel run a processor without fibers may gain some)
    if
    (
        !contact_.active()
     || returnReduce(label(all.nSegments()), sumOp<label>()) == 0
    )
    {
        return;
    }

    scalar aMax = 0;
    scalar lMax = 0;
    scalar lMin = GREAT;
    scalar LMax = 0;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        aMax = max(aMax, 0.5*all.material[f].d);
        LMax = max(LMax, scalar(all.contourLength(f)));
    }
    for (const double l : all.l)
    {
        lMax = max(lMax, l);
        lMin = min(lMin, l);
    }
    reduceBounds(aMax, lMax, lMin, LMax);
    if (lRef <= 0)
    {
        lRef = lMax;
    }
    if (LRef <= 0)
    {
        // The longest fiber at the first start (kept across restarts)
        LRef = LMax;
    }
    contact_.setFiberLength(LRef);
    contact_.start(lRef, etaRef, friction_);
    const fiberCore::ContactParameters& par = contact_.parameters();
    const scalar cutoff = par.ev.cutoffDistance(aMax, aMax, aMax);
    const label nEx = contact_.nExcluded() > 0
        ? contact_.nExcluded() : (lMin < cutoff ? 2 : 1);

    // parallel hook (fiberParallel.H): the walls each processor lacks
    // lie beyond the reach of its segments
    if (wall_.active())
    {
        fiberParallel::checkWallReach(cloudName_, LRef + cutoff);
    }
    box_ = periodicBox(shifts, rotational);
    for (int d = 0; d < 3 && Pstream::parRun(); ++d)
    {
        // A processor without the cyclic pair still pairs halo segments
        // across it
        bool periodic = box_.periodic[d];
        scalar L = box_.length[d];
        reduce(periodic, orOp<bool>());
        reduce(L, maxOp<scalar>());
        box_.periodic[d] = periodic;
        box_.length[d] = L;
    }
    nExcluded_ = nEx;
    cutoff_ = cutoff;
    aMax_ = aMax;
    lMax_ = lMax;
    try
    {
        verlet_.reset
        (
            new fiberCore::VerletList(cutoff, contact_.skin(aMax), box_, nEx)
        );
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "Cloud " << cloudName_ << ": " << e.what() << exit(FatalError);
    }
    logStart(nEx, lRef, etaRef);
    readTestHooks();
}


void Foam::fiberContactManager::updateFamilies
(
    const fiberCore::FiberSet& all,
    std::vector<label>& family,
    std::vector<label>& familyIndex
) const
{
    // A family ends when no pair that its exclusion hides is within the
    // contact cut-off: the pairs then switch on at zero force
    std::map<label, std::vector<int>> members;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        const label fam = family[all.segBegin(f)];
        if (fam >= 0)
        {
            members[fam].push_back(f);
        }
    }
    const fiberCore::ExcludedVolume& ev = contact_.parameters().ev;
    std::vector<int> first;
    for (const auto& entry : members)
    {
        first.clear();
        for (const int f : entry.second)
        {
            first.push_back(familyIndex[all.segBegin(f)]);
        }
        const double a = 0.5*all.material[entry.second[0]].d;
        if
        (
            fiberCore::familySeparated
            (
                all, entry.second, first, nExcluded_,
                ev.cutoffDistance(a, a, a), box_
            )
        )
        {
            for (const int f : entry.second)
            {
                for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
                {
                    family[k] = -1;
                    familyIndex[k] = k - all.segBegin(f);
                }
            }
        }
    }
}


void Foam::fiberContactManager::collectSegments
(
    const fiberCore::FiberSet& all,
    const std::vector<label>& family,
    const std::vector<label>& familyIndex
)
{
    // A family is one fiber for the neighbour search; the key orders the
    // pairs (and so each segment's sum of pair loads) as in serial
    all.toSegments(own_);
    const int nOwn = all.nSegments();
    ownIds_.resize(nOwn);
    ownKeys_.resize(nOwn);
    for (int f = 0; f < all.nFibers(); ++f)
    {
        for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
        {
            ownKeys_[k] = {int(all.id[f]), k - all.segBegin(f)};
            ownIds_[k] = family[k] >= 0
              ? fiberCore::SegmentId{int(family[k]), int(familyIndex[k])}
              : ownKeys_[k];
        }
    }
    if (Pstream::parRun() && !noHalo_)
    {
        // Any segment within the cut-off of an own one comes; the skin on
        // top keeps the halo's membership, and so the list, for a while
        // (one range and grid for all processors: the start's skin)
        halo_.exchange
        (
            own_, ownKeys_, ownIds_, all.v, all.w,
            cutoff_ + contact_.skin(aMax_), lMax_, box_
        );
    }
    const int n = nOwn + int(halo_.segments().size());
    const std::vector<fiberCore::SegmentId>& haloKeys = halo_.keys();
    auto key = [&](const int q) -> const fiberCore::SegmentId&
    {
        return q < nOwn ? ownKeys_[q] : haloKeys[q - nOwn];
    };
    auto before = [&](const int p, const int q)
    {
        const fiberCore::SegmentId& a = key(p);
        const fiberCore::SegmentId& b = key(q);
        return a.fiber < b.fiber || (a.fiber == b.fiber && a.index < b.index);
    };
    source_.resize(n);
    for (int q = 0; q < n; ++q)
    {
        source_[q] = q;
    }
    // (a serial FiberSet is in key order but after a split: no sort, and
    // the loads need no copy)
    inOrder_ = n == nOwn
     && std::is_sorted(source_.begin(), source_.end(), before);
    if (!inOrder_)
    {
        std::sort(source_.begin(), source_.end(), before);
    }
    segments_.resize(n);
    ids_.resize(n);
    v_.resize(n);
    w_.resize(n);
    for (int m = 0; m < n; ++m)
    {
        const int q = source_[m];
        const bool own = q < nOwn;
        const int h = q - nOwn;
        segments_[m] = own ? own_[q] : halo_.segments()[h];
        ids_[m] = own ? ownIds_[q] : halo_.ids()[h];
        v_[m] = own ? all.v[q] : halo_.v()[h];
        w_[m] = own ? all.w[q] : halo_.w()[h];
    }
}


void Foam::fiberContactManager::keepOwnLoads(const fiberCore::FiberSet& all)
{
    const int nOwn = all.nSegments();
    const bool implicit = loads_.hasResponse();
    for (std::size_t m = 0; m < source_.size() && !inOrder_; ++m)
    {
        const int k = source_[m];
        if (k < nOwn)
        {
            loads_.force[k] = mergedLoads_.force[m];
            loads_.torque[k] = mergedLoads_.torque[m];
            if (implicit)
            {
                loads_.Rvv[k] = mergedLoads_.Rvv[m];
                loads_.Rvw[k] = mergedLoads_.Rvw[m];
                loads_.Rwv[k] = mergedLoads_.Rwv[m];
                loads_.Rww[k] = mergedLoads_.Rww[m];
            }
        }
    }

    // The largest pair in FiberSet indices (a halo partner: the own
    // segment twice; its fiber id is kept apart for the report)
    fiberCore::LargestContact c = contact_.largest();
    if (c.i >= 0)
    {
        const int i = source_[c.i];
        const int j = source_[c.j];
        const fiberCore::SegmentId& ki =
            i < nOwn ? ownKeys_[i] : halo_.keys()[i - nOwn];
        const fiberCore::SegmentId& kj =
            j < nOwn ? ownKeys_[j] : halo_.keys()[j - nOwn];
        largestFiber_[0] = ki.fiber;
        largestFiber_[1] = kj.fiber;
        c.i = i < nOwn ? i : j;
        c.j = j < nOwn ? j : i;
        contact_.setLargest(c);
    }
}


void Foam::fiberContactManager::countPairs
(
    const std::vector<fiberCore::NeighbourPair>& pairs
)
{
    // Each pair once over the processors: on the one of its first segment
    // (the smaller key)
    const int nOwn = int(own_.size());
    nContacts_ = 0;
    fiberPairs_.clear();
    for (const int k : contact_.activePairs())
    {
        if (source_[pairs[k].i] >= nOwn)
        {
            continue;
        }
        ++nContacts_;
        if (source_[pairs[k].j] >= nOwn)
        {
            ++nCross_;
        }
        const int fi = ids_[pairs[k].i].fiber;
        const int fj = ids_[pairs[k].j].fiber;
        fiberPairs_.emplace_back(std::min(fi, fj), std::max(fi, fj));
    }
    ++nCrossSteps_;
    std::sort(fiberPairs_.begin(), fiberPairs_.end());
    nFiberContacts_ = label
    (
        std::unique(fiberPairs_.begin(), fiberPairs_.end())
      - fiberPairs_.begin()
    );
}


void Foam::fiberContactManager::computeLoads
(
    const fiberCore::FiberSet& all,
    const std::vector<label>& family,
    const std::vector<label>& familyIndex,
    const scalar dt
)
{
    collectSegments(all, family, familyIndex);
    bool rebuilt = false;
    try
    {
        if (affine_)
        {
            // Any affine map keeps the test exact (VerletList.H); the fit
            // only makes it a good predictor of the motion
            flow_ = fiberCore::VerletList::fitLinearFlow(segments_, v_, box_);
            verlet_->advance(lastDt_);
            verlet_->setLinearFlow(flow_);
        }
        lastDt_ = dt;
        if (contact_.skinAuto())
        {
            verlet_->setSkin(autoSkin(all, dt));
        }
        rebuilt = verlet_->update(segments_, ids_);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "Cloud " << cloudName_ << ": " << e.what() << exit(FatalError);
    }
    if (dumpInterval_ > 0 && nSteps_ % dumpInterval_ == 0)
    {
        dumpNeighbours(rebuilt);
    }
    ++nSteps_;

    // Parallel: the pairs with an own segment (a pair of two halo
    // segments is another processor's)
    const int nOwn = all.nSegments();
    const std::vector<fiberCore::NeighbourPair>* pairs = &verlet_->pairs();
    if (Pstream::parRun())
    {
        ownPairs_.clear();
        for (const fiberCore::NeighbourPair& p : *pairs)
        {
            if (source_[p.i] < nOwn || source_[p.j] < nOwn)
            {
                ownPairs_.push_back(p);
            }
        }
        pairs = &ownPairs_;
    }

    // (in key order already: the pair loads straight into loads_)
    fiberCore::SegmentLoads& pairLoads = inOrder_ ? loads_ : mergedLoads_;
    loads_.reset(nOwn);
    pairLoads.reset(segments_.size());
    contact_.setStep(dt);
    const bool implicit = contact_.parameters().implicit;
    if (implicit)
    {
        loads_.resetResponse(nOwn);
        pairLoads.resetResponse(segments_.size());
    }
    // (the last step's rates: friction, and the implicit response's
    // reference and approach)
    static const std::vector<fiberCore::Vector3> atRest;
    const bool moving = friction_.active() || implicit;
    contact_.addLoads
    (
        segments_, moving ? v_ : atRest, moving ? w_ : atRest, *pairs,
        pairLoads
    );
    keepOwnLoads(all);
    countPairs(*pairs);
    // The wall loads follow the pair loads on each segment, as before
    nWallContacts_ = wall_.active()
        ? wall_.contactLoads
          (
              own_, moving ? all.v : atRest, moving ? all.w : atRest,
              contact_.parameters(), loads_
          )
        : 0;
}


void Foam::fiberContactManager::beforeBreakage
(
    const fiberCore::FiberSet& all,
    const std::vector<label>& family,
    const std::vector<label>& familyIndex
)
{
    joinFamily_ = family;
    joinIndex_ = familyIndex;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
        {
            if (joinFamily_[k] < 0)
            {
                joinFamily_[k] = all.id[f];
                joinIndex_[k] = k - all.segBegin(f);
            }
        }
    }
}


void Foam::fiberContactManager::joinFamilies
(
    const fiberCore::FiberSet& all,
    const long firstNewId,
    std::vector<label>& family,
    std::vector<label>& familyIndex
) const
{
    // A split keeps the global segment order: joinFamily_ still lines up
    for (int f = 0; f < all.nFibers(); ++f)
    {
        if (all.id[f] >= firstNewId)
        {
            for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
            {
                family[k] = joinFamily_[k];
                familyIndex[k] = joinIndex_[k];
            }
        }
    }
}


void Foam::fiberContactManager::reportLargest
(
    const fiberCore::FiberSet& all,
    const scalar time
)
{
    const fiberCore::LargestContact& c = contact_.largest();
    maxLoad_ = max(maxLoad_, scalar(c.fN));
    if (c.fN <= 1.25*reportedLoad_ || c.i < 0)
    {
        return;
    }
    reportedLoad_ = c.fN;
    const fiberCore::ContactParameters& par = contact_.parameters();
    const int fi = all.fiberOf(c.i);
    const int fj = all.fiberOf(c.j);
    const scalar a = 0.5*max(all.material[fi].d, all.material[fj].d);
    const scalar L = max(all.contourLength(fi), all.contourLength(fj));
    const scalar delta = par.ev.overlapUnderLoad(c.fN, a);
    Info<< "fiberCloud " << cloudName_ << ": time " << time
        << ": largest pair load so far " << c.fN << " N (" << c.fN/par.ev.Aev
        << " Aev, " << c.fN/max(VSMALL, contact_.etaUsed()*contact_.shearRateRef()*sqr(L))
        << " eta shearRateRef L^2), overlap " << delta << " m ("
        << delta/a << " a), fibers " << largestFiber_[0] << " and "
        << largestFiber_[1] << endl;
}


void Foam::fiberContactManager::requestRebuild()
{
    if (!verlet_)
    {
        return;
    }
    verlet_->requestRebuild();
    if (Pstream::parRun() && nCrossSteps_ > 0)
    {
        // (every processor writes at the same steps: collective)
        label nCross = returnReduce(nCross_, sumOp<label>());
        label nSent = returnReduce(halo_.nSent(), sumOp<label>());
        const label nBuilds = returnReduce(label(verlet_->nBuilds()), maxOp<label>());
        Info<< "fiberCloud " << cloudName_ << ": contacts across"
            << " processors: " << nCross << " pair-steps in the last "
            << nCrossSteps_ << " steps; halo " << scalar(nSent)/nCrossSteps_
            << " segments sent per step (" << fiberHalo::recordBytes()
            << " B each), neighbour-list builds so far " << nBuilds << endl;
        nCross_ = 0;
        nCrossSteps_ = 0;
        halo_.resetCounts();
    }
}


void Foam::fiberContactManager::reduceBounds
(
    scalar& aMax,
    scalar& lMax,
    scalar& lMin,
    scalar& LMax
) const
{
    // Every processor's neighbour search and contact law the serial one's
    reduce(aMax, maxOp<scalar>());
    reduce(lMax, maxOp<scalar>());
    reduce(lMin, minOp<scalar>());
    reduce(LMax, maxOp<scalar>());
}


Foam::label Foam::fiberContactManager::nBuilds() const
{
    return verlet_ ? verlet_->nBuilds() : -1;
}


// ************************************************************************* //
