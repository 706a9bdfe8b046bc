/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberChainMap.H"
#include "fiberCloud.H"
#include "coreVectors.H"
#include "fiberChainOrder.H"
#include "fiberParallel.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberChainMap::fiberChainMap(const fvMesh& mesh)
:
    mesh_(mesh),
    shifts_(periodicTransforms(mesh)),
    rotational_(anyRotates(shifts_)),
    isOutlet_(mesh.boundaryMesh().size(), false),
    planar_(planarMode(mesh)),
    nProjected_(0),
    nProjectedLogged_(0),
    maxOutOfPlane_(0)
{
    // Until the cloud sets them: every patch of type "patch"
    forAll(mesh.boundaryMesh(), patchi)
    {
        isOutlet_[patchi] =
            mesh.boundaryMesh()[patchi].type() == polyPatch::typeName;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberChainMap::sortSegments(Cloud<fiberSegment>& cloud)
{
    // Fibers in id order, deterministic (usually in that order already)
    byFiber_.clear();
    byFiber_.reserve(cloud.size());
    for (fiberSegment& s : cloud)
    {
        byFiber_.push_back({s.fiberId(), s.segmentIndex(), &s});
    }
    sortIntoChains
    (
        byFiber_,
        [](const segmentRef& r) { return chainKey(r.fiberId, r.index); }
    );
}


void Foam::fiberChainMap::readChain(const label fiberId, const word& cloudName)
{
    const scalar d = chain_[0]->diameter();
    dirs_.clear();
    lengths_.clear();
    for (label i = 0; i < label(chain_.size()); ++i)
    {
        const fiberSegment& s = *chain_[i];
        if (s.segmentIndex() != i)
        {
            FatalErrorInFunction
                << "Fiber " << fiberId << " of cloud " << cloudName
                << ": segment indices must be 0.." << label(chain_.size()) - 1
                << ", found " << s.segmentIndex() << " at position " << i
                << " (a missing or repeated segment)" << exit(FatalError);
        }
        if (s.diameter() != d)
        {
            FatalErrorInFunction
                << "Fiber " << fiberId << " of cloud " << cloudName
                << ": segment " << i << " has diameter " << s.diameter()
                << ", segment 0 has " << d
                << " (one diameter per fiber)" << exit(FatalError);
        }
        dirs_.push_back(toEigen(s.direction()));
        lengths_.push_back(s.length());
    }
}


bool Foam::fiberChainMap::projectDirections
(
    const label fiberId,
    const word& cloudName
)
{
    bool projected = false;
    // Only a direction with an out-of-plane part is touched: the core keeps
    // a direction in the plane exactly (a coordinate-axis normal), so this
    // acts on seeded or written input only, never on round-off of a step
    for (label i = 0; i < label(dirs_.size()); ++i)
    {
        fiberCore::Vector3& p = dirs_[i];
        const double pn = p.dot(planar_.n);
        if (pn == 0)
        {
            continue;
        }
        const fiberCore::Vector3 q = planar_.inPlane(p);
        if (!(q.norm() > 1e-6*p.norm()))
        {
            FatalErrorInFunction
                << "Fiber " << fiberId << " of cloud " << cloudName
                << ", segment " << i << ": direction " << toFoam(p)
                << " is normal to the plane of the 2-D mesh (empty"
                << " direction " << toFoam(planar_.n) << "): a 2-D run needs"
                << " fibers in the plane (seed them with randomPlanar or"
                << " in-plane hinges)" << exit(FatalError);
        }
        maxOutOfPlane_ = max(maxOutOfPlane_, mag(pn)/p.norm());
        p = q;
        ++nProjected_;
        projected = true;
    }
    return projected;
}


Foam::label Foam::fiberChainMap::referenceSegment() const
{
    // The first segment whose particle sits at its centre (a segment
    // parked on an outlet or wall face does not)
    label ref = 0;
    while
    (
        ref < label(chain_.size())
     && chain_[ref]->status() >= fiberCloud::statusOutlet
    )
    {
        ++ref;
    }
    return ref == label(chain_.size()) ? 0 : ref;
}


fiberCore::Vector3 Foam::fiberChainMap::firstHinge(const label ref) const
{
    return firstHinge(chain_[ref]->startHinge(), dirs_, lengths_, ref);
}


void Foam::fiberChainMap::unwrapRotational
(
    const fiberCore::Vector3& x0,
    const label ref
)
{
    // The transform that makes the chain continuous: the image of each
    // particle's start hinge nearest to the chain's hinge (a parked
    // segment: its neighbour's transform)
    fiberCore::Vector3 xi = x0;
    for (label i = 0; i < label(chain_.size()); ++i)
    {
        const fiberSegment& s = *chain_[i];
        if (i > ref && s.status() < fiberCloud::statusOutlet)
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
                    xform_[i] = j;
                }
            }
        }
        else if (i > ref)
        {
            xform_[i] = xform_[i - 1];
        }
        if (xform_[i] >= 0)
        {
            dirs_[i] = toEigen(shifts_[xform_[i]].rotate(s.direction()));
        }
        xi += lengths_[i]*dirs_[i].normalized();
    }
}


void Foam::fiberChainMap::addChain
(
    const fiberCore::Vector3& x0,
    const fiberCore::FiberMaterial& m,
    const label fiberId,
    const bool toPlane
)
{
    const int f = fibers_.addFiber(x0, dirs_, lengths_, m, fiberId);

    // Rates and AB2 history from the particles (written at write times: a
    // restart continues exactly), in the reference frame
    const int k0 = fibers_.segBegin(f);
    for (label i = 0; i < label(chain_.size()); ++i)
    {
        const fiberSegment& s = *chain_[i];
        const int k = k0 + i;
        if (xform_[i] >= 0)
        {
            const periodicTransform& T = shifts_[xform_[i]];
            fibers_.v[k] = toEigen(T.rotate(s.v()));
            fibers_.w[k] = toEigen(T.rotate(s.w()));
            fibers_.vHist[k] = toEigen(T.rotate(s.vHist()));
            fibers_.wHist[k] = toEigen(T.rotate(s.wHist()));
        }
        else
        {
            fibers_.v[k] = toEigen(s.v());
            fibers_.w[k] = toEigen(s.w());
            fibers_.vHist[k] = toEigen(s.vHist());
            fibers_.wHist[k] = toEigen(s.wHist());
        }
        segs_.push_back(chain_[i]);
        toPlane_.push_back(toPlane);
        family_.push_back(s.family());
        familyIndex_.push_back(s.familyIndex());
    }
    fibers_.hasHistory[f] = chain_[0]->hasHistory() ? 1 : 0;

    if (planar_.on())
    {
        // Rates and history as the planar solve gives them (where they are
        // not: written by a 3-D run): v in the plane, w along the normal
        for (label i = 0; i < label(chain_.size()); ++i)
        {
            const int k = k0 + i;
            planar_.keepInPlane(fibers_.v[k]);
            planar_.keepInPlane(fibers_.vHist[k]);
            planar_.keepAlongNormal(fibers_.w[k]);
            planar_.keepAlongNormal(fibers_.wHist[k]);
        }
    }
}


void Foam::fiberChainMap::orderByCell()
{
    order_.resize(fibers_.nFibers());
    for (int f = 0; f < fibers_.nFibers(); ++f)
    {
        order_[f] = f;
    }
    std::stable_sort
    (
        order_.begin(), order_.end(),
        [&](const int a, const int b)
        {
            return segs_[fibers_.segBegin(a)]->cell()
                < segs_[fibers_.segBegin(b)]->cell();
        }
    );
}


void Foam::fiberChainMap::writeSegment(const int f, const int i, const int k)
{
    fiberSegment& s = *segs_[k];
    s.fiberId() = fibers_.id[f];
    s.segmentIndex() = i;
    s.direction() = toFoam(fibers_.p[k]);
    s.v() = toFoam(fibers_.v[k]);
    s.w() = toFoam(fibers_.w[k]);
    s.vHist() = toFoam(fibers_.vHist[k]);
    s.wHist() = toFoam(fibers_.wHist[k]);
    s.hasHistory() = fibers_.hasHistory[f];
    s.family() = family_[k];
    s.familyIndex() = familyIndex_[k];
    s.hingeAngle() = i == 0 ? 0 : fibers_.hingeAngle(f, i);
    s.status() = family_[k] >= 0
        ? fiberCloud::statusInFamily : fiberCloud::statusActive;
}


void Foam::fiberChainMap::leaveThroughBoundary(fiberSegment& s, const point& c)
{
    // parallel hook (fiberParallel.H): a processor face stops the run
    fiberParallel::checkProcessorFace(s, mesh_, c);

    // Through a cyclic pair (shift it back in) or out of the domain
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
        return;
    }

    // Outside: parked on the face where it stopped. Beyond an outlet
    // (outletPatches) the fiber leaves once all its segments are out;
    // beyond any other boundary (a wall the contact did not hold, an
    // inlet) it is kept
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const label patchi = pbm.whichPatch(s.face());
    const bool outlet = patchi >= 0 && isOutlet_[patchi];
    s.status() =
        outlet ? fiberCloud::statusOutlet : fiberCloud::statusBeyondWall;
}


Foam::fiberSegment& Foam::fiberChainMap::moveSegment
(
    const Vector<label>& D,
    const int f,
    const int i,
    const int k,
    const int h
)
{
    fiberSegment& s = *segs_[k];
    point c
    (
        toFoam(fibers_.x[h])
      + 0.5*fibers_.l[k]*toFoam(fibers_.p[k])
    );

    // 2-D (one cell thick, empty patches): the centre stays in the
    // mesh's plane (planar mode: a chain whose directions were
    // projected in this gather moves onto its plane once)
    for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
    {
        if (D[cmpt] == -1 && !toPlane_[k])
        {
            c[cmpt] = s.position()[cmpt];
        }
    }
    writeSegment(f, i, k);

    // Through the internal faces to the new centre
    s.track(c - s.position(), 0);
    if
    (
        s.onBoundaryFace()
     && magSqr(s.position() - c) > sqr(1e-9*s.length())
    )
    {
        leaveThroughBoundary(s, c);
    }
    return s;
}


void Foam::fiberChainMap::recordExit(const int f, const int k0, const int N)
{
    // The record: the mean of the parked particles (on the outlet
    // faces), the patch of segment 0's face
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    point place(Zero);
    for (label i = 0; i < N; ++i)
    {
        place += segs_[k0 + i]->position();
    }
    exits_.push_back
    ({
        label(fibers_.id[f]),
        pbm.whichPatch(segs_[k0]->face()),
        place/N,
        scalar(fibers_.contourLength(f)),
        label(N)
    });
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fiberCore::PlanarMode Foam::fiberChainMap::planarMode(const polyMesh& mesh)
{
    // solutionD: -1 for the direction of the empty patches (one cell thick)
    const Vector<label>& D = mesh.solutionD();
    label nEmpty = 0;
    fiberCore::Vector3 n = fiberCore::Vector3::Zero();
    for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
    {
        if (D[cmpt] == -1)
        {
            ++nEmpty;
            n[cmpt] = 1;
        }
    }
    return nEmpty == 1 ? fiberCore::PlanarMode(n) : fiberCore::PlanarMode();
}


fiberCore::Vector3 Foam::fiberChainMap::firstHinge
(
    const point& startHinge,
    const std::vector<fiberCore::Vector3>& dirs,
    const std::vector<double>& lengths,
    const label ref
)
{
    fiberCore::Vector3 x0 = toEigen(startHinge);
    for (label i = ref - 1; i >= 0; --i)
    {
        x0 -= lengths[i]*dirs[i].normalized();
    }
    return x0;
}



void Foam::fiberChainMap::gather
(
    Cloud<fiberSegment>& cloud,
    const scalar E,
    const scalar sigmaU,
    const label nextFiberId
)
{
    sortSegments(cloud);

    // The FiberSet and the work arrays keep their storage between steps
    fibers_.x.clear();
    fibers_.p.clear();
    fibers_.l.clear();
    fibers_.v.clear();
    fibers_.w.clear();
    fibers_.vHist.clear();
    fibers_.wHist.clear();
    fibers_.hasHistory.clear();
    fibers_.dtHist.clear();
    fibers_.material.clear();
    fibers_.id.clear();
    fibers_.segOffset.assign(1, 0);
    fibers_.nextId = 0;
    segs_.clear();
    toPlane_.clear();
    family_.clear();
    familyIndex_.clear();
    forEachChain
    (
        byFiber_,
        [](const segmentRef& r) { return r.fiberId; },
        [&](const label fiberId, const label b, const label e)
        {
            chain_.clear();
            for (label j = b; j < e; ++j)
            {
                chain_.push_back(byFiber_[j].s);
            }
            readChain(fiberId, cloud.name());
            const bool projected =
                planar_.on() && projectDirections(fiberId, cloud.name());

            // A projected chain: in the plane of its reference segment's
            // centre (not of its start hinge along the old direction)
            const label ref = referenceSegment();
            const fiberCore::Vector3 x0 = projected
              ? firstHinge
                (
                    chain_[ref]->position()
                  - 0.5*lengths_[ref]*toFoam(dirs_[ref].normalized()),
                    dirs_, lengths_, ref
                )
              : firstHinge(ref);
            xform_.assign(chain_.size(), -1);
            if (rotational_)
            {
                unwrapRotational(x0, ref);
            }

            fiberCore::FiberMaterial m;
            m.d = chain_[0]->diameter();
            m.E = E;
            m.sigmaU = sigmaU;
            addChain(x0, m, fiberId, projected);
        }
    );
    fibers_.nextId = std::max(fibers_.nextId, long(nextFiberId));
    orderByCell();

    if (nProjected_ > 0 && nProjectedLogged_ == 0)
    {
        // Once (the start's gather and the first step's see the same
        // input)
        Info<< "fiberCloud " << cloud.name() << ": planar mode: "
            << nProjected_ << " segment directions with an out-of-plane"
            << " part (largest |p.n| " << maxOutOfPlane_ << ") projected"
            << " into the plane" << endl;
        nProjectedLogged_ = nProjected_;
    }
}


Foam::label Foam::fiberChainMap::scatter
(
    Cloud<fiberSegment>& cloud,
    scalar& lengthOut
)
{
    const Vector<label>& D = mesh_.solutionD();

    std::vector<fiberSegment*> removed;
    label nRemoved = 0;
    exits_.clear();
    parked_.clear();
    for (int o = 0; o < fibers_.nFibers(); ++o)
    {
        const int f = fiberInOrder(o);
        const int k0 = fibers_.segBegin(f);
        const int h0 = fibers_.hingeBegin(f);
        const int N = fibers_.nSegments(f);
        bool allOut = true;
        bool anyParked = false;
        for (label i = 0; i < N; ++i)
        {
            const int k = k0 + i;
            const fiberSegment& s = moveSegment(D, f, i, k, h0 + i);
            allOut = allOut && s.status() == fiberCloud::statusOutlet;
            anyParked =
                anyParked || s.status() == fiberCloud::statusBeyondWall;
        }
        if (anyParked)
        {
            parked_.push_back(label(fibers_.id[f]));
        }
        if (allOut)
        {
            recordExit(f, k0, N);
            removed.insert(removed.end(), &segs_[k0], &segs_[k0] + N);
            ++nRemoved;
            lengthOut += fibers_.contourLength(f);
        }
    }
    for (fiberSegment* s : removed)
    {
        cloud.deleteParticle(*s);
    }
    segs_.clear();
    return nRemoved;
}


Foam::labelUList Foam::fiberChainMap::cells(const int f)
{
    const int N = fibers_.nSegments(f);
    const int k0 = fibers_.segBegin(f);
    if (cells_.size() < N)
    {
        cells_.setSize(2*N);
    }
    for (label i = 0; i < N; ++i)
    {
        cells_[i] = segs_[k0 + i]->cell();
    }
    return labelUList(cells_.begin(), N);
}


Foam::scalar Foam::fiberChainMap::maxHingeAngle() const
{
    scalar a = 0;
    for (int f = 0; f < fibers_.nFibers(); ++f)
    {
        for (int h = 1; h < fibers_.nSegments(f); ++h)
        {
            a = max(a, fibers_.hingeAngle(f, h));
        }
    }
    return a;
}


// ************************************************************************* //
