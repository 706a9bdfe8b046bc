/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberContactManager.H"
#include <algorithm>
#include "contactModel.H"
#include "frictionModel.H"
#include "wallModel.H"
#include "neighbour/SplitFamily.H"
#include <map>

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
    nContacts_(0),
    nFiberContacts_(0),
    nWallContacts_(0),
    maxLoad_(0),
    reportedLoad_(0),
    nExcluded_(1)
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
            box.periodic[k] = true;
            box.length[k] = mag(s);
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
    if (!contact_.active() || all.nSegments() == 0)
    {
        // (an empty cloud never gains fibers: no neighbour list needed)
        return;
    }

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
    if (lRef <= 0)
    {
        lRef = lMax;
    }
    if (LRef <= 0)
    {
        // The longest fiber at the first start (kept across restarts)
        for (int f = 0; f < all.nFibers(); ++f)
        {
            LRef = max(LRef, scalar(all.contourLength(f)));
        }
    }
    contact_.setFiberLength(LRef);
    contact_.start(lRef, etaRef, friction_);
    const fiberCore::ContactParameters& par = contact_.parameters();
    const scalar cutoff = par.ev.cutoffDistance(aMax, aMax, aMax);
    const label nEx = contact_.nExcluded() > 0
        ? contact_.nExcluded() : (lMin < cutoff ? 2 : 1);

    box_ = periodicBox(shifts, rotational);
    nExcluded_ = nEx;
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
    Info<< "fiberCloud " << cloudName_ << ": contact Aev " << par.ev.Aev
        << " N, Bev " << par.ev.Bev << ", cutoff " << par.ev.hCut
        << " (axis distance " << cutoff << " m), skin "
        << contact_.skin(aMax) << " m, nExcluded " << nEx << ", lRef "
        << lRef << " m, eta "
        << (contact_.etaGiven() > 0 ? contact_.etaGiven() : etaRef)
        << " Pa s; overlap at 10 Aev: "
        << par.ev.overlapUnderLoad(10*par.ev.Aev, aMax) << " m" << nl
        << endl;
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


void Foam::fiberContactManager::computeLoads
(
    const fiberCore::FiberSet& all,
    const std::vector<label>& family,
    const std::vector<label>& familyIndex,
    const scalar dt
)
{
    // A family is one fiber for the neighbour search
    all.toSegments(segments_);
    ids_.resize(all.nSegments());
    for (int f = 0; f < all.nFibers(); ++f)
    {
        for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
        {
            ids_[k] = family[k] >= 0
              ? fiberCore::SegmentId{int(family[k]), int(familyIndex[k])}
              : fiberCore::SegmentId{int(all.id[f]), k - all.segBegin(f)};
        }
    }
    try
    {
        verlet_->update(segments_, ids_);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "Cloud " << cloudName_ << ": " << e.what() << exit(FatalError);
    }

    loads_.reset(all.nSegments());
    contact_.setStep(dt);
    const bool implicit = contact_.parameters().implicit;
    if (implicit)
    {
        loads_.resetResponse(all.nSegments());
    }
    // (the last step's rates: friction, and the implicit response's
    // reference and approach)
    static const std::vector<fiberCore::Vector3> atRest;
    const bool moving = friction_.active() || implicit;
    const std::vector<fiberCore::Vector3>& v = moving ? all.v : atRest;
    const std::vector<fiberCore::Vector3>& w = moving ? all.w : atRest;
    nContacts_ = contact_.addLoads(segments_, v, w, verlet_->pairs(), loads_);
    nWallContacts_ = wall_.active()
        ? wall_.contactLoads(segments_, v, w, contact_.parameters(), loads_)
        : 0;

    // Fiber pairs (a family counts as its pre-split fiber)
    fiberPairs_.clear();
    const std::vector<fiberCore::NeighbourPair>& pairs = verlet_->pairs();
    for (const int k : contact_.activePairs())
    {
        const int fi = ids_[pairs[k].i].fiber;
        const int fj = ids_[pairs[k].j].fiber;
        fiberPairs_.emplace_back(std::min(fi, fj), std::max(fi, fj));
    }
    std::sort(fiberPairs_.begin(), fiberPairs_.end());
    nFiberContacts_ = label
    (
        std::unique(fiberPairs_.begin(), fiberPairs_.end())
      - fiberPairs_.begin()
    );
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
        << delta/a << " a), fibers " << label(all.id[fi]) << " and "
        << label(all.id[fj]) << endl;
}


void Foam::fiberContactManager::requestRebuild()
{
    if (verlet_)
    {
        verlet_->requestRebuild();
    }
}


Foam::label Foam::fiberContactManager::nBuilds() const
{
    return verlet_ ? verlet_->nBuilds() : -1;
}


// ************************************************************************* //
