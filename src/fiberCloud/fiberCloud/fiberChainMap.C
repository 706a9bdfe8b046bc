/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberChainMap.H"
#include "fiberCloud.H"
#include "coreVectors.H"
#include "fiberChainOrder.H"
#include "fiberParallel.H"
#include "fiberStraddle.H"
#include "cyclicPolyPatch.H"
#include <algorithm>
#include <cstdlib>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

namespace
{
    //- Walk steps before the findCell fallback (a segment centre moves a
    //  fraction of a cell per step)
    const Foam::label maxWalk = 64;

    //- Persistent path: a direction that is a unit vector to roundoff is
    //  the FiberSet's own, kept bit for bit (normalising it again would
    //  change its last bits); any other is normalised
    fiberCore::Vector3 unitDirection(const fiberCore::Vector3& d)
    {
        return std::abs(d.squaredNorm() - 1) <= 1e-12 ? d : d.normalized();
    }
}


Foam::fiberChainMap::fiberChainMap(const fvMesh& mesh, const bool persistent)
:
    mesh_(mesh),
    shifts_(periodicTransforms(mesh)),
    rotational_(anyRotates(shifts_)),
    isOutlet_(mesh.boundaryMesh().size(), false),
    planar_(planarMode(mesh)),
    nProjected_(0),
    nProjectedLogged_(0),
    maxOutOfPlane_(0),
    // A 2-D mesh keeps the particles' out-of-plane coordinate: the
    // particle path every step
    persistent_(persistent && cmptMin(mesh.solutionD()) > 0),
    fullGather_(true),
    moveAll_(false),
    wrap_(false),
    nWalks_(0),
    nFallbacks_(0),
    nParticleSteps_(0),
    nSyncs_(0)
{
    // Until the cloud sets them: every patch of type "patch"
    forAll(mesh.boundaryMesh(), patchi)
    {
        isOutlet_[patchi] =
            mesh.boundaryMesh()[patchi].type() == polyPatch::typeName;
    }
    // Serial, translations only: fibers across a cyclic pair walk through
    // it (in parallel the owner layer locates fibers across processors by
    // their unwrapped centres; a rotational image also turns the vectors)
    // (FIBERFOAM_CYCLIC_PARTICLEPATH=1: the particle path there, as
    // before: for comparisons, tests/cases/cyclicPersistent)
    wrap_ =
        persistent_ && shifts_.size() && !rotational_ && !Pstream::parRun()
     && !std::getenv("FIBERFOAM_CYCLIC_PARTICLEPATH");
    if (persistent_)
    {
        makePlanes();
        bounds_ = boundBox(mesh.points(), false);
    }
    if (persistent_ && Pstream::parRun())
    {
        // parallel hook (fiberStraddle.H): fibers across processors
        straddle_.reset(new fiberStraddle(*this));
    }
}


Foam::fiberChainMap::~fiberChainMap()
{}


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


void Foam::fiberChainMap::readRates(const label i, const int k)
{
    // Rates and AB2 history of chain segment i into FiberSet segment k, in
    // the chain's reference frame (rotated where the chain was unwrapped)
    const fiberSegment& s = *chain_[i];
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
    // Persistent path: the FiberSet's own hinge, written with the
    // particle (bit-for-bit restarts); else from the tracked position
    const fiberSegment& s = *chain_[ref];
    return firstHinge
    (
        persistent_ && s.hingeKnown() ? s.hinge() : s.startHinge(),
        dirs_, lengths_, ref
    );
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
    if (persistent_)
    {
        for (fiberCore::Vector3& d : dirs_)
        {
            d = unitDirection(d);
        }
    }
    const int f = fibers_.addFiber
    (
        x0, dirs_, lengths_, m, fiberId, !persistent_
    );

    // Rates and AB2 history from the particles (written at write times: a
    // restart continues exactly), in the reference frame
    const int k0 = fibers_.segBegin(f);
    for (label i = 0; i < label(chain_.size()); ++i)
    {
        const fiberSegment& s = *chain_[i];
        const int k = k0 + i;
        readRates(i, k);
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
    s.hinge() = toFoam(fibers_.x[fibers_.hingeBegin(f) + i]);
    s.status() = family_[k] >= 0
        ? fiberCloud::statusInFamily : fiberCloud::statusActive;
}


void Foam::fiberChainMap::leaveThroughBoundary(fiberSegment& s, const point& c)
{
    // parallel hook (fiberParallel.H): a processor face stops the run
    fiberParallel::checkProcessorFace(s, mesh_, c);

    // Through a cyclic pair (shift it back in) or out of the domain; the
    // walks start at the particle's cell and, through a cyclic face, at
    // the cell across it
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    label across = -1;
    if (persistent_ && s.face() >= mesh_.nInternalFaces())
    {
        const polyPatch& pp = pbm[pbm.whichPatch(s.face())];
        if (isA<cyclicPolyPatch>(pp))
        {
            const cyclicPolyPatch& cpp = refCast<const cyclicPolyPatch>(pp);
            across = cpp.neighbPatch().faceCells()[s.face() - pp.start()];
        }
    }
    point target = c;
    label celli = locate(c, s.cell());
    label used = -1;
    forAll(shifts_, j)
    {
        if (celli >= 0)
        {
            break;
        }
        target = shifts_[j].map(c);
        celli = locate(target, across);
        used = j;
    }
    if (celli >= 0)
    {
        s.relocate(target, celli);
        if (used >= 0 && s.hingeKnown())
        {
            s.hinge() = shifts_[used].map(s.hinge());
        }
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
    if (persistent_)
    {
        // From the centre of the segment's cell: where the track stops
        // does not depend on where a stale particle was (restarts)
        s.relocate(mesh_.cellCentres()[cell_[k]], cell_[k]);
    }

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
    else if (persistent_)
    {
        // At its centre: placed from its cell's centre, so that the
        // position does not depend on where the stale particle was (a
        // restart from any write gives the same positions)
        place(s, c, s.cell());
    }
    return s;
}


void Foam::fiberChainMap::makePlanes()
{
    // One contiguous record per cell face: a walk step reads one or two
    // cache lines instead of the mesh's face lists
    const cellList& cells = mesh_.cells();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    cellWalk_.resize(cells.size());
    planes_.clear();
    planes_.reserve(2*mesh_.nInternalFaces() + mesh_.nBoundaryFaces());
    forAll(cells, celli)
    {
        cellWalk_[celli].begin = label(planes_.size());
        for (const label facei : cells[celli])
        {
            const bool owner = own[facei] == celli;
            const vector n =
                (owner ? 1 : -1)*Sf[facei]/(mag(Sf[facei]) + VSMALL);
            label next = facei < mesh_.nInternalFaces()
                ? (owner ? nei[facei] : own[facei]) : -1;
            const label patchi =
                next < 0 && wrap_ ? pbm.whichPatch(facei) : -1;
            if (patchi >= 0 && isA<cyclicPolyPatch>(pbm[patchi]))
            {
                const cyclicPolyPatch& cpp =
                    refCast<const cyclicPolyPatch>(pbm[patchi]);
                next = -2 - cpp.neighbPatch().faceCells()[facei - cpp.start()];
            }
            planes_.push_back({n, n & Cf[facei], next});
        }
        cellWalk_[celli].end = label(planes_.size());
        makeInnerBox(celli);
    }
}


void Foam::fiberChainMap::makeInnerBox(const label celli)
{
    // The cell's point bounding box, made symmetric about the cell centre
    // C (half-widths h) and scaled by s so that for every face plane
    // max over the box of n & x = (n & C) + s sum_j |n_j| h_j <= d - m.
    // The margin m = 1e-9 (|C| + |h|) is far above the round-off of the
    // walk's (n & c) - d (a few ulp of |c|) and of the box's own bounds,
    // so a point the box holds is one the plane scan finds behind every
    // plane: the walk's result is unchanged, bit for bit
    cellWalk& w = cellWalk_[celli];
    const point& C = mesh_.cellCentres()[celli];
    const boundBox bb(mesh_.points(), mesh_.cellPoints()[celli], false);
    const vector h = min(C - bb.min(), bb.max() - C);
    const scalar m = 1e-9*(mag(C) + mag(h));
    scalar s = 1;
    for (label j = w.begin; j < w.end; ++j)
    {
        const facePlane& q = planes_[j];
        const scalar den =
            mag(q.n.x())*h.x() + mag(q.n.y())*h.y() + mag(q.n.z())*h.z();
        const scalar room = q.d - (q.n & C) - m;
        s = den > 0 ? min(s, room/den) : (room < 0 ? -1 : s);
    }
    if (s > 0 && cmptMin(h) >= 0)
    {
        w.lo = C - s*h;
        w.hi = C + s*h;
    }
    else
    {
        // No box (C on or beyond a plane: a warped cell): never holds
        w.lo = point::uniform(GREAT);
        w.hi = point::uniform(-GREAT);
    }
}


Foam::label Foam::fiberChainMap::walk
(
    label celli,
    const point& c,
    label* exitNext
) const
{
    // Through the face whose plane c lies farthest beyond, until c is
    // behind every face plane of the cell (a convex cell holds it). The
    // inner box first: most centres stay well inside their cell
    for (label it = 0; it < maxWalk; ++it)
    {
        const cellWalk& w = cellWalk_[celli];
        if
        (
            c.x() >= w.lo.x() && c.x() <= w.hi.x()
         && c.y() >= w.lo.y() && c.y() <= w.hi.y()
         && c.z() >= w.lo.z() && c.z() <= w.hi.z()
        )
        {
            return celli;
        }
        const facePlane* out = nullptr;
        scalar beyond = 0;
        const facePlane* e = planes_.data() + w.end;
        const facePlane* q = planes_.data() + w.begin;
        for (; q < e; ++q)
        {
            const scalar dOut = (q->n & c) - q->d;
            if (dOut > beyond)
            {
                beyond = dOut;
                out = q;
            }
        }
        if (!out)
        {
            return celli;
        }
        if (out->next < 0)
        {
            if (exitNext)
            {
                *exitNext = out->next;
            }
            return -1;
        }
        celli = out->next;
    }
    return -2;
}


Foam::label Foam::fiberChainMap::locate
(
    const point& p,
    const label hint
) const
{
    if (persistent_ && !bounds_.contains(p))
    {
        // (the octree would search its nearest leaf for it)
        return -1;
    }
    if (persistent_ && hint >= 0)
    {
        // A walk that ends in a cell has found p inside the mesh; one that
        // leaves it may have crossed a concave part: the octree decides
        const label celli = walk(hint, p);
        if (celli >= 0)
        {
            return celli;
        }
    }
    return mesh_.findCell(p);
}


void Foam::fiberChainMap::place
(
    fiberSegment& s,
    const point& c,
    const label celli
) const
{
    // Behind every face plane of the cell (its centre is too): the track
    // from the centre stays inside it. Else (a warped or concave cell)
    // tracked from where the particle is
    if (walk(celli, c) == celli)
    {
        s.relocate(c, celli);
    }
    else
    {
        s.track(c - s.position(), 0);
    }
}


void Foam::fiberChainMap::prefetchWalks(const int o) const
{
    // Hints only: no result depends on them
    const int n = fibers_.nFibers();
    if (o + 3 < n)
    {
        const int g = fiberInOrder(o + 3);
        const int k0 = fibers_.segBegin(g);
        __builtin_prefetch(fibers_.x.data() + fibers_.hingeBegin(g));
        __builtin_prefetch(fibers_.p.data() + k0);
        __builtin_prefetch(fibers_.l.data() + k0);
        __builtin_prefetch(cell_.cdata() + k0);
    }
    for (int ahead = 1; ahead <= 2; ++ahead)
    {
        if (o + ahead >= n)
        {
            break;
        }
        const int g = fiberInOrder(o + ahead);
        const int k0 = fibers_.segBegin(g);
        const int k1 = k0 + fibers_.nSegments(g);
        for (int k = k0; k < k1; ++k)
        {
            if (cell_[k] < 0 || cell_[k] >= label(cellWalk_.size()))
            {
                continue;
            }
            const cellWalk& w = cellWalk_[cell_[k]];
            if (ahead == 2)
            {
                __builtin_prefetch(&w);
            }
            else
            {
                const facePlane* q = planes_.data() + w.begin;
                __builtin_prefetch(q);
                __builtin_prefetch(q + 3);
            }
        }
    }
}


bool Foam::fiberChainMap::walkFiber(const int f)
{
    const int k0 = fibers_.segBegin(f);
    const int h0 = fibers_.hingeBegin(f);
    const int N = fibers_.nSegments(f);
    if (live_[f])
    {
        // Its particles are current: a parked one keeps the particle path
        for (label i = 0; i < N; ++i)
        {
            if (segs_[k0 + i]->status() >= fiberCloud::statusOutlet)
            {
                return false;
            }
        }
    }
    newCells_.resize(N);
    newImages_.resize(N);
    for (label i = 0; i < N; ++i)
    {
        const int k = k0 + i;
        const point c
        (
            toFoam(fibers_.x[h0 + i]) + 0.5*fibers_.l[k]*toFoam(fibers_.p[k])
        );
        ++nWalks_;
        label img = wrap_ ? image_[k] : -1;
        label exitNext = -1;
        label celli = walk(cell_[k], image(c, img), &exitNext);
        if (celli == -1 && exitNext <= -2)
        {
            // Through a cyclic face (wrap_): into the image across it
            celli = wrapThrough(c, -2 - exitNext, img);
        }
        else if (celli == -2)
        {
            // A warped or concave cell: the octree
            ++nFallbacks_;
            celli = mesh_.findCell(image(c, img));
        }
        if (celli < 0)
        {
            return false;
        }
        newCells_[i] = celli;
        newImages_[i] = img;
    }
    // (segment 0 beyond a cyclic: the next gather moves the chain to its
    // image, moveChainToImage; here only whether the others' images then
    // are transforms of shifts_, else the particle path)
    for (label i = 1; wrap_ && newImages_[0] >= 0 && i < N; ++i)
    {
        label rel = -1;
        if (!relativeImage(newImages_[i], newImages_[0], rel))
        {
            return false;
        }
    }
    for (label i = 0; i < N; ++i)
    {
        cell_[k0 + i] = newCells_[i];
    }
    if (wrap_)
    {
        for (label i = 0; i < N; ++i)
        {
            image_[k0 + i] = newImages_[i];
        }
    }
    live_[f] = 0;
    return true;
}


Foam::label Foam::fiberChainMap::wrapThrough
(
    const point& c,
    const label across,
    label& img
) const
{
    label celli = locate(c, across);
    img = -1;
    forAll(shifts_, j)
    {
        if (celli >= 0)
        {
            break;
        }
        celli = locate(shifts_[j].map(c), across);
        img = j;
    }
    if (celli < 0)
    {
        img = -1;
    }
    return celli;
}


void Foam::fiberChainMap::findImages(const int f)
{
    // The transform whose image of the unwrapped centre is nearest the
    // particle (at its centre's image: a gather reads current particles)
    const int k0 = fibers_.segBegin(f);
    const int h0 = fibers_.hingeBegin(f);
    for (int i = 0; i < fibers_.nSegments(f); ++i)
    {
        const int k = k0 + i;
        const point c
        (
            toFoam(fibers_.x[h0 + i]) + 0.5*fibers_.l[k]*toFoam(fibers_.p[k])
        );
        const point& at = segs_[k]->position();
        label best = -1;
        scalar dBest = magSqr(c - at);
        forAll(shifts_, j)
        {
            const scalar d = magSqr(shifts_[j].map(c) - at);
            if (d < dBest)
            {
                dBest = d;
                best = j;
            }
        }
        image_[k] = best;
    }
}


bool Foam::fiberChainMap::relativeImage
(
    const label img,
    const label img0,
    label& rel
) const
{
    // The transform s_img - s_img0 (translations), if shifts_ has it
    const vector t =
        (img < 0 ? vector::zero : shifts_[img].s) - shifts_[img0].s;
    const scalar tol = 1e-9*magSqr(shifts_[img0].s);
    if (magSqr(t) <= tol)
    {
        rel = -1;
        return true;
    }
    forAll(shifts_, j)
    {
        if (magSqr(shifts_[j].s - t) <= tol)
        {
            rel = j;
            return true;
        }
    }
    return false;
}


void Foam::fiberChainMap::moveChainToImage(const int f)
{
    // As the gather from the particles moves a fiber whose segment 0
    // crossed: its first hinge through segment 0's transform, the chain
    // rebuilt from it (regather); the others' images relative to it
    const int k0 = fibers_.segBegin(f);
    const label img0 = image_[k0];
    for (int i = 1; i < fibers_.nSegments(f); ++i)
    {
        relativeImage(image_[k0 + i], img0, image_[k0 + i]);
    }
    image_[k0] = -1;
    const int h0 = fibers_.hingeBegin(f);
    fibers_.x[h0] = toEigen(shifts_[img0].map(toFoam(fibers_.x[h0])));
    fibers_.rebuildHinges(f);
}


bool Foam::fiberChainMap::moveFiber
(
    const Vector<label>& D,
    const int f,
    bool& anyParked
)
{
    const int k0 = fibers_.segBegin(f);
    const int h0 = fibers_.hingeBegin(f);
    const int N = fibers_.nSegments(f);
    bool allOut = true;
    anyParked = false;
    for (label i = 0; i < N; ++i)
    {
        const int k = k0 + i;
        const fiberSegment& s = moveSegment(D, f, i, k, h0 + i);
        allOut = allOut && s.status() == fiberCloud::statusOutlet;
        anyParked = anyParked || s.status() == fiberCloud::statusBeyondWall;
        cell_[k] = s.cell();
    }
    if (f < label(live_.size()))
    {
        live_[f] = 1;
    }
    ++nParticleSteps_;
    return allOut;
}


void Foam::fiberChainMap::syncParticles()
{
    if (!persistent_ || fullGather_)
    {
        // Every particle is current (the particle path), or synchronised
        // since the last gather
        return;
    }
    if (straddle_)
    {
        // parallel hook (fiberStraddle.H): the particles of the fibers
        // across processors, on the processors holding their centres
        straddle_->sync();
    }
    for (int f = 0; f < fibers_.nFibers(); ++f)
    {
        if (!live_[f])
        {
            // Its centres are in the cells the walk found: placed there
            // (as after a track, without one)
            const int k0 = fibers_.segBegin(f);
            const int h0 = fibers_.hingeBegin(f);
            for (label i = 0; i < fibers_.nSegments(f); ++i)
            {
                const int k = k0 + i;
                writeSegment(f, i, k);
                // (beyond a cyclic: at its centre's image, with its hinge,
                // as the particle path relocates it)
                const label img = wrap_ ? image_[k] : -1;
                if (img >= 0)
                {
                    segs_[k]->hinge() = shifts_[img].map(segs_[k]->hinge());
                }
                place
                (
                    *segs_[k],
                    image
                    (
                        toFoam(fibers_.x[h0 + i])
                      + 0.5*fibers_.l[k]*toFoam(fibers_.p[k]),
                        img
                    ),
                    cell_[k]
                );
            }
            live_[f] = 1;
        }
    }
    fullGather_ = true;
    ++nSyncs_;
}


void Foam::fiberChainMap::moveOrRemove
(
    const Vector<label>& D,
    const int f,
    std::vector<fiberSegment*>& removed,
    label& nRemoved,
    scalar& lengthOut
)
{
    bool anyParked = false;
    const bool allOut = moveFiber(D, f, anyParked);
    if (anyParked)
    {
        parked_.push_back(label(fibers_.id[f]));
    }
    if (allOut)
    {
        const int k0 = fibers_.segBegin(f);
        const int N = fibers_.nSegments(f);
        recordExit(f, k0, N);
        removed.insert(removed.end(), &segs_[k0], &segs_[k0] + N);
        ++nRemoved;
        lengthOut += fibers_.contourLength(f);
    }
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



void Foam::fiberChainMap::clearFibers()
{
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
}


void Foam::fiberChainMap::gatherAll
(
    Cloud<fiberSegment>& cloud,
    const scalar E,
    const scalar sigmaU,
    const label nextFiberId
)
{
    sortSegments(cloud);
    if (straddle_)
    {
        // parallel hook (fiberStraddle.H): the segments of this
        // processor's fibers from the others
        straddle_->exchange(cloud);
    }

    clearFibers();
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
    live_.assign(fibers_.nFibers(), 1);
    cell_.setSize(label(segs_.size()));
    forAll(cell_, k)
    {
        cell_[k] = segs_[k]->cell();
    }
    image_.assign(segs_.size(), -1);
    for (int f = 0; wrap_ && f < fibers_.nFibers(); ++f)
    {
        findImages(f);
    }
    if (straddle_)
    {
        straddle_->afterGather();  // parallel hook (fiberStraddle.H)
    }
    fullGather_ = false;
    moveAll_ = false;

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


void Foam::fiberChainMap::regather
(
    const int f,
    const scalar E,
    const scalar sigmaU,
    const word& cloudName
)
{
    // As gatherAll reads the fiber (3-D, no projection), in its place
    const int k0 = fibers_.segBegin(f);
    const int N = fibers_.nSegments(f);
    const label fiberId = label(fibers_.id[f]);
    chain_.assign(&segs_[k0], &segs_[k0] + N);
    readChain(fiberId, cloudName);
    const label ref = referenceSegment();
    const fiberCore::Vector3 x0 = firstHinge(ref);
    xform_.assign(chain_.size(), -1);
    if (rotational_)
    {
        unwrapRotational(x0, ref);
    }
    int h = fibers_.hingeBegin(f);
    fibers_.x[h] = x0;
    for (label i = 0; i < N; ++i, ++h)
    {
        const int k = k0 + i;
        const fiberSegment& s = *chain_[i];
        fibers_.p[k] = unitDirection(dirs_[i]);
        fibers_.l[k] = lengths_[i];
        fibers_.x[h + 1] = fibers_.x[h] + lengths_[i]*fibers_.p[k];
        readRates(i, k);
        family_[k] = s.family();
        familyIndex_[k] = s.familyIndex();
        cell_[k] = s.cell();
    }
    if (wrap_)
    {
        findImages(f);
    }
    fibers_.hasHistory[f] = chain_[0]->hasHistory() ? 1 : 0;
    fibers_.material[f].d = chain_[0]->diameter();
    fibers_.material[f].E = E;
    fibers_.material[f].sigmaU = sigmaU;
}


void Foam::fiberChainMap::gather
(
    Cloud<fiberSegment>& cloud,
    const scalar E,
    const scalar sigmaU,
    const label nextFiberId
)
{
    if (!persistent_ || fullGather_)
    {
        gatherAll(cloud, E, sigmaU, nextFiberId);
        return;
    }

    // The FiberSet is the state; a fiber the last scatter moved on the
    // particle path is read again from its particles (wrapped through a
    // cyclic, parked segments skipped), as gatherAll would
    for (int f = 0; f < fibers_.nFibers(); ++f)
    {
        if (live_[f])
        {
            regather(f, E, sigmaU, cloud.name());
        }
        else if (wrap_ && image_[fibers_.segBegin(f)] >= 0)
        {
            moveChainToImage(f);
        }
    }
    fibers_.nextId = std::max(fibers_.nextId, long(nextFiberId));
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
    const bool all = !persistent_ || moveAll_;
    if (all)
    {
        live_.assign(fibers_.nFibers(), 1);
    }
    for (int o = 0; o < fibers_.nFibers(); ++o)
    {
        const int f = fiberInOrder(o);
        const bool remote = straddle_ && straddle_->remote(f);
        if (!all)
        {
            prefetchWalks(o);
        }
        if (!remote && !all && walkFiber(f))
        {
            // Inside the mesh: the particles wait for the next sync
            continue;
        }
        if (straddle_)
        {
            // parallel hook (fiberStraddle.H): located after the loop
            straddle_->defer(f);
            continue;
        }
        moveOrRemove(D, f, removed, nRemoved, lengthOut);
    }
    if (straddle_)
    {
        // parallel hook (fiberStraddle.H): the fibers across processors
        // keep their state; the others take the particle path
        for (const int f : straddle_->resolve())
        {
            moveOrRemove(D, f, removed, nRemoved, lengthOut);
        }
    }
    // (parallel hook, fiberStraddle.H: a sync on every processor)
    if (straddle_ ? fiberStraddle::any(all || nRemoved) : (all || nRemoved))
    {
        // The fibers change (removed, renumbered): every particle current,
        // the next gather reads them
        syncParticles();
        fullGather_ = true;
    }
    for (fiberSegment* s : removed)
    {
        cloud.deleteParticle(*s);
    }
    if (fullGather_)
    {
        segs_.clear();
    }
    return nRemoved;
}


Foam::labelUList Foam::fiberChainMap::cells(const int f)
{
    // Contiguous per fiber
    return labelUList(&cell_[fibers_.segBegin(f)], fibers_.nSegments(f));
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
