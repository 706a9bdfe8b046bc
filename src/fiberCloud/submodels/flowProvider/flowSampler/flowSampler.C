/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowSampler.H"
#include "periodicShifts.H"
#include "fiberSegment.H"
#include "Cloud.H"
#include "cyclicPolyPatch.H"
#include "flowCaseParts.H"
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- s = (1 - w) s + w b
    void blend
    (
        fiberCore::FlowSample& s,
        const fiberCore::FlowSample& b,
        const double w
    )
    {
        s.u = (1 - w)*s.u + w*b.u;
        s.Omega = (1 - w)*s.Omega + w*b.Omega;
        s.eta = (1 - w)*s.eta + w*b.eta;
        s.gradU = (1 - w)*s.gradU + w*b.gradU;
        s.hasGradU = s.hasGradU && b.hasGradU;
    }

    //- Squared distance from pt to the segment x + s p, s in [0, l]
    double distSqr
    (
        const fiberCore::Vector3& pt,
        const fiberCore::Vector3& x,
        const fiberCore::Vector3& p,
        const double l
    )
    {
        const double s = std::min(std::max((pt - x).dot(p), 0.0), l);
        return (pt - x - s*p).squaredNorm();
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::flowSampler::rotateBack
(
    fiberCore::FlowSample& s,
    const label xf
) const
{
    if (xf < 0 || !shifts_[xf].rotates)
    {
        return;
    }
    const tensor& R = shifts_[xf].R;
    fiberCore::Matrix3 Re;
    for (direction i = 0; i < 3; ++i)
    {
        for (direction j = 0; j < 3; ++j)
        {
            Re(i, j) = R(i, j);
        }
    }
    s.u = Re.transpose()*s.u;
    s.Omega = Re.transpose()*s.Omega;
    if (s.hasGradU)
    {
        s.gradU = Re.transpose()*s.gradU*Re;
    }
}


Foam::label Foam::flowSampler::locate
(
    const point& pt,
    const label hint,
    point& at,
    label& xf
) const
{
    at = pt;
    xf = -1;
    label celli = -1;
    // A point beyond the mesh's bounding box (an unwrapped point beyond a
    // cyclic patch) is in no cell: no walk to the boundary, no octree
    const bool inBox = searchBox_.contains(pt);
    if (inBox && hint >= 0)
    {
        celli = search_.findCell(pt, hint);
    }
    if (inBox && celli < 0)
    {
        celli = search_.findCell(pt, -1);
    }
    forAll(shifts_, j)
    {
        if (celli >= 0)
        {
            break;
        }
        at = shifts_[j].map(pt);
        celli = search_.findCell(at, -1);
        xf = j;
    }
    if (celli < 0)
    {
        xf = -1;
    }
    return celli;
}


Foam::label Foam::flowSampler::segmentCell(const int k) const
{
    if (segCell_[k] != -2)
    {
        return segCell_[k];
    }
    const fiberCore::Vector3 c = x_[k] + 0.5*l_[k]*p_[k];
    const point pc(c.x(), c.y(), c.z());
    label celli = -1;
    if
    (
        sameMesh_ && fiberCells_[k] >= 0
     && (
            !checkCentres_
         || centreInCell
            (
                image(pc, nearestImage(pc, fiberCells_[k])), fiberCells_[k]
            )
        )
    )
    {
        celli = fiberCells_[k];
    }
    else
    {
        point at;
        label xf;
        celli = locate(pc, seed_, at, xf);
        if (celli < 0)
        {
            ++nOutside_;
            if (maxShare_ < 1 && !sameMesh_ && inFiberMesh(pc))
            {
                segUncovered_[k] = 1;
            }
            celli = search_.findNearestCell(pc, -1);
        }
    }

    // The particle lies in the mesh, the unwrapped chain may not: the
    // image of the centre closest to the cell centre
    segCell_[k] = celli;
    segShift_[k] = nearestImage(pc, celli);
    return celli;
}


Foam::label Foam::flowSampler::nearestImage
(
    const point& pc,
    const label celli
) const
{
    const point& cc = flowMesh_.C()[celli];
    if (magSqr(pc - cc) < identityRadius2_)
    {
        // Nearer the cell centre than half the shortest translation: every
        // image is farther (|pc + s - cc| >= |s| - |pc - cc|), so the loop
        // would keep -1
        return -1;
    }
    label best = -1;
    forAll(shifts_, j)
    {
        if (magSqr(shifts_[j].map(pc) - cc) < magSqr(image(pc, best) - cc))
        {
            best = j;
        }
    }
    return best;
}


bool Foam::flowSampler::inFiberMesh(const point& pt) const
{
    return fiberMesh_.findCell(pt) >= 0;
}


bool Foam::flowSampler::centreInCell(const point& pt, const label celli)
    const
{
    // The walk's test (fiberChainMap) with a margin above its round-off:
    // a centre the walk placed in the cell passes; one beyond a processor
    // face (held by another processor) does not
    const vectorField& Cf = flowMesh_.faceCentres();
    const vectorField& Sf = flowMesh_.faceAreas();
    const labelList& own = flowMesh_.faceOwner();
    const point& C = flowMesh_.cellCentres()[celli];
    const scalar m = 1e-9*(mag(C) + cbrt(flowMesh_.cellVolumes()[celli]));
    for (const label facei : flowMesh_.cells()[celli])
    {
        // beyond the plane by more than m: d > m |Sf| (no square root)
        const scalar d = ((pt - Cf[facei]) & Sf[facei])
            *(own[facei] == celli ? 1 : -1);
        if (d > 0 && d*d > m*m*magSqr(Sf[facei]))
        {
            return false;
        }
    }
    return true;
}


void Foam::flowSampler::startStep() const
{
    const label ti = fiberMesh_.time().timeIndex();
    if (ti == stepIndex_)
    {
        return;
    }
    // The last step is complete: its share exactly
    if (nStep_ > 0 && nStepUncovered_ > maxShare_*nStep_)
    {
        stopUncovered(nStepUncovered_, nStep_, true);
    }
    // (the samples at the start time are the start-up checks', not a
    // step's: no reference for the first step's early check)
    nPrevStep_ =
        stepIndex_ == fiberMesh_.time().startTimeIndex() ? 0 : nStep_;
    nStep_ = 0;
    nStepUncovered_ = 0;
    stepIndex_ = ti;
    stepTime_ = fiberMesh_.time().timeName();
}


void Foam::flowSampler::uncovered() const
{
    ++nStepUncovered_;
    // At once when the previous step's count is exceeded
    if (nPrevStep_ > 0 && nStepUncovered_ > maxShare_*nPrevStep_)
    {
        stopUncovered(nStepUncovered_, nPrevStep_, false);
    }
}


void Foam::flowSampler::stopUncovered
(
    const label nU,
    const label n,
    const bool done
) const
{
    const Time& rt = fiberMesh_.time();
    FatalErrorInFunction
        << "In the fibers' step to time "
        << (done ? stepTime_ : rt.timeName())
        << ": " << nU << " flow samples lie in the fiber case's mesh but"
        << " outside the flow mesh of " << source_.c_str() << ", "
        << std::round(1000.0*nU/n)/10 << " % of " << n << " samples ("
        << (done ? "that step's" : "the previous step's") << " count),"
        << " more than the " << 100*maxShare_ << " % allowed ("
        << shareKeyword_.c_str() << ")." << nl
        << "The fibers have moved where the flow case has no flow (its mesh,"
        << " bounding box " << flowMesh_.bounds() << ", does not cover the"
        << " fiber case's, " << fiberMesh_.bounds() << "): there they get"
        << " the nearest cell's values. Read a flow case that covers the"
        << " fibers' path, or shorten endTime" << exit(FatalError);
}


inline void Foam::flowSampler::advanceToNearestSegment
(
    const fiberCore::Vector3& xq,
    int& k
) const
{
    while
    (
        k + 1 < nSeg_
     && distSqr(xq, x_[k + 1], p_[k + 1], l_[k + 1])
      < distSqr(xq, x_[k], p_[k], l_[k])
    )
    {
        ++k;
    }
}


inline Foam::label Foam::flowSampler::sampleFastPath
(
    const interpolationModel& a,
    const fiberCore::Vector3& xq,
    const point& pt,
    const label hint,
    int& k,
    fiberCore::FlowSample& s,
    point& at,
    label& xf
) const
{
    // Fast path: in the previous point's cell, else in the cell of the
    // point's segment (its particle's cell, same mesh only): bit for bit
    // the sample of the search in sample() when the point (or its
    // periodic image) is in that cell
    label fast = -1;
    if (hint >= 0 && a.sampleInCell(pt, hint, s))
    {
        fast = hint;
    }
    else if (sameMesh_ && nSeg_)
    {
        advanceToNearestSegment(xq, k);
        // (an unwrapped point beyond a cyclic patch: its image next to the
        // segment's cell, the one image in the mesh)
        if (fiberCells_[k] >= 0)
        {
            const label segCell = segmentCell(k);
            const point im(image(pt, segShift_[k]));
            if
            (
                (segCell != hint || segShift_[k] >= 0)
             && a.sampleInCell(im, segCell, s)
            )
            {
                fast = segCell;
                at = im;
                xf = segShift_[k];
            }
        }
    }
    return fast;
}


inline Foam::label Foam::flowSampler::sampleByWalk
(
    const interpolationModel& a,
    const point& pt,
    label celli,
    fiberCore::FlowSample& s,
    label& exitFace
) const
{
    exitFace = -1;
    const vectorField& Cf = flowMesh_.faceCentres();
    const vectorField& Sf = flowMesh_.faceAreas();
    const labelList& own = flowMesh_.faceOwner();
    const labelList& nei = flowMesh_.faceNeighbour();
    const cellList& cells = flowMesh_.cells();
    for (label step = 0; step < maxWalk_; ++step)
    {
        label next = -1;
        scalar farthest = 0;
        for (const label facei : cells[celli])
        {
            // Distance beyond the face plane, outward from celli
            scalar d = ((pt - Cf[facei]) & Sf[facei])/mag(Sf[facei]);
            if (own[facei] != celli)
            {
                d = -d;
            }
            if (d > farthest)
            {
                farthest = d;
                next = facei;
            }
        }
        if (next < 0 || next >= flowMesh_.nInternalFaces())
        {
            exitFace = next;
            return -1;
        }
        celli = own[next] == celli ? nei[next] : own[next];
        if (a.sampleInCell(pt, celli, s))
        {
            return celli;
        }
    }
    return -1;
}


inline Foam::label Foam::flowSampler::sampleAcrossCyclic
(
    const interpolationModel& a,
    const point& pt,
    const label exitFace,
    fiberCore::FlowSample& s,
    point& at,
    label& xf
) const
{
    const polyBoundaryMesh& pbm = flowMesh_.boundaryMesh();
    const cyclicPolyPatch* cpp =
        isA<cyclicPolyPatch>(pbm[pbm.whichPatch(exitFace)]);
    if (!cpp)
    {
        return -1;
    }
    // The cell beyond the cyclic face; the images in the order the search
    // tries them (the first that lies in a cell is the search's image)
    const label start =
        cpp->neighbPatch().faceCells()[exitFace - cpp->start()];
    label unused = -1;
    forAll(shifts_, j)
    {
        const point im(shifts_[j].map(pt));
        if (!searchBox_.contains(im))
        {
            continue;
        }
        const label celli = a.sampleInCell(im, start, s)
            ? start : sampleByWalk(a, im, start, s, unused);
        if (celli >= 0)
        {
            at = im;
            xf = j;
            return celli;
        }
    }
    return -1;
}


inline Foam::label Foam::flowSampler::sampleWalks
(
    const interpolationModel& a,
    const point& pt,
    const label hint,
    const int k,
    fiberCore::FlowSample& s,
    point& at,
    label& xf
) const
{
    // From the previous point's cell, the point itself
    label exitFace = -1;
    label celli = hint >= 0 ? sampleByWalk(a, pt, hint, s, exitFace) : -1;
    if (celli >= 0)
    {
        return celli;
    }
    // From the cell of the point's segment, the image next to it (an
    // unwrapped point beyond a cyclic patch; the image the search would
    // map, bit for bit), where sampleFastPath tried that cell
    if (sameMesh_ && nSeg_ && fiberCells_[k] >= 0)
    {
        const label segCell = segmentCell(k);
        if (segCell != hint || segShift_[k] >= 0)
        {
            const point im(image(pt, segShift_[k]));
            label exitIm = -1;
            celli = sampleByWalk(a, im, segCell, s, exitIm);
            if (celli >= 0)
            {
                at = im;
                xf = segShift_[k];
                return celli;
            }
            if (segShift_[k] < 0)
            {
                exitFace = exitIm;
            }
        }
    }
    // A point beyond the bounding box that walked out through a cyclic
    // face (a segment across the cyclic): its image from the cell beyond
    if (exitFace >= 0 && !searchBox_.contains(pt))
    {
        celli = sampleAcrossCyclic(a, pt, exitFace, s, at, xf);
    }
    return celli;
}


inline void Foam::flowSampler::sampleNearestCell
(
    const interpolationModel& a,
    const interpolationModel* b,
    const scalar wb,
    const point& pt,
    const bool counting,
    fiberCore::FlowSample& s,
    fiberCore::FlowSample& sb
) const
{
    // Outside the domain: nearest cell centre value
    ++nOutside_;
    if (counting && inFiberMesh(pt))
    {
        uncovered();
    }
    const label nearest = search_.findNearestCell(pt, -1);
    a.cellValue(nearest, s);
    if (b)
    {
        b->cellValue(nearest, sb);
        blend(s, sb, wb);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowSampler::flowSampler
(
    const fvMesh& flowMesh,
    const fvMesh& fiberMesh,
    const scalar maxOutsideShare,
    const string& source,
    const string& shareKeyword
)
:
    flowMesh_(flowMesh),
    fiberMesh_(fiberMesh),
    maxShare_(maxOutsideShare),
    source_(source),
    shareKeyword_(shareKeyword),
    search_(flowMesh),
    shifts_(periodicTransforms(flowMesh)),
    identityRadius2_(0),
    searchBox_(flowMesh.bounds()),
    sameMesh_(&flowMesh == &fiberMesh),
    checkCentres_(false),
    seed_(-1),
    x_(nullptr),
    p_(nullptr),
    l_(nullptr),
    nSeg_(0),
    nOutside_(0),
    stepIndex_(-1),
    nStep_(0),
    nStepUncovered_(0),
    nPrevStep_(0)
{
    const scalar tol = 1e-9*mag(flowMesh.bounds().span());
    if (shifts_.size() && !anyRotates(shifts_))
    {
        // 0.45 of the shortest translation, not 0.5: far from a tie
        scalar sMin = GREAT;
        for (const periodicTransform& T : shifts_)
        {
            sMin = min(sMin, mag(T.s));
        }
        identityRadius2_ = sqr(0.45*sMin);
    }
    if (!sameMesh_ && flowMesh.nCells() == fiberMesh.nCells())
    {
        // (local: on a processor of a parallel run, its own cells; no
        // reduction, the decomposed parts are compared one by one)
        sameMesh_ = fiberMesh.nCells() == 0
         || max(mag(flowMesh.cellCentres() - fiberMesh.cellCentres())) <= tol;
    }
    if (!sameMesh_)
    {
        // A parallel run on the undecomposed flow case of the fiber case's
        // undecomposed mesh: its cells by cellProcAddressing
        cellMap_ = flowCaseParts::cellMap(fiberMesh, flowMesh, tol);
        sameMesh_ = !cellMap_.empty();
    }
    // A segment's cell on another processor's side (parallel run, a
    // separate flow case): checked. (The live provider samples the fiber
    // mesh itself, as before)
    checkCentres_ = Pstream::parRun() && sameMesh_ && &flowMesh != &fiberMesh;
    // (grown by far more than the search's tolerances)
    searchBox_.inflate(1e-6);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::flowSampler::flowCell(const label celli) const
{
    if (sameMesh_)
    {
        return mapped(celli);
    }
    const point& pt = fiberMesh_.C()[celli];
    const label flowi = search_.findCell(pt, -1);
    return flowi >= 0 ? flowi : search_.findNearestCell(pt, -1);
}


void Foam::flowSampler::checkCoverage(const dictionary& coeffs) const
{
    if (sameMesh_)
    {
        return;
    }
    const boundBox& flowBox = flowMesh_.bounds();
    const boundBox& fiberBox = fiberMesh_.bounds();
    if (!flowBox.overlaps(fiberBox))
    {
        FatalIOErrorInFunction(coeffs)
            << "The flow mesh of " << source_.c_str() << " (keyword case),"
            << " bounding box " << flowBox << ", and the fiber case's mesh,"
            << " bounding box " << fiberBox << ", do not overlap: the fibers"
            << " would"
            << " see no flow at all." << nl
            << "Read the flow case the fibers were seeded for (keyword"
            << " case), or bring the meshes to the same place and units"
            << " (blockMesh scale, transformPoints)" << exit(FatalIOError);
    }
    if (maxShare_ >= 1)
    {
        return;
    }

    // The segment centres of the fiber case's clouds (read by now)
    label n = 0;
    label nOut = 0;
    point firstOut(Zero);
    const HashTable<const Cloud<fiberSegment>*> clouds
    (
        fiberMesh_.lookupClass<Cloud<fiberSegment>>()
    );
    forAllConstIters(clouds, iter)
    {
        for (const fiberSegment& seg : *iter())
        {
            ++n;
            const point pt(seg.position());
            point at;
            label xf;
            if (locate(pt, -1, at, xf) < 0)
            {
                if (!nOut)
                {
                    firstOut = pt;
                }
                ++nOut;
            }
        }
    }
    if (nOut > maxShare_*n)
    {
        FatalIOErrorInFunction(coeffs)
            << nOut << " of the " << n << " fiber segments ("
            << std::round(1000.0*nOut/n)/10 << " %) have their centres"
            << " outside the flow mesh of " << source_.c_str()
            << " (keyword case), more than the " << 100*maxShare_
            << " % allowed (" << shareKeyword_.c_str() << "); the first at "
            << firstOut << "." << nl
            << "The flow mesh, bounding box " << flowBox << ", does not cover"
            << " the fiber case's, " << fiberBox << ": read the flow case the"
            << " fibers were seeded for, or seed them where the flow case has"
            << " its flow" << exit(FatalIOError);
    }
    if (nOut)
    {
        Info<< "        " << nOut << " of " << n << " segment centres lie"
            << " outside the flow mesh" << endl;
    }
}


void Foam::flowSampler::setFiber
(
    const labelUList& cells,
    const fiberCore::Vector3* x,
    const fiberCore::Vector3* p,
    const double* l
) const
{
    nSeg_ = cells.size();
    fiberCells_.resize(nSeg_);
    for (int k = 0; k < nSeg_; ++k)
    {
        fiberCells_[k] = mapped(cells[k]);
    }
    x_ = x;
    p_ = p;
    l_ = l;
    segCell_.assign(nSeg_, -2);
    segShift_.assign(nSeg_, -1);
    segUncovered_.assign(nSeg_, 0);
    seed_ = (sameMesh_ && nSeg_) ? fiberCells_[0] : -1;
}


void Foam::flowSampler::sample
(
    const interpolationModel& a,
    const interpolationModel* b,
    const scalar wb,
    const fiberCore::Vector3* x,
    const int n,
    fiberCore::FlowSample* out
) const
{
    // Coverage counts (another mesh only)
    const bool counting = maxShare_ < 1 && !sameMesh_;
    if (counting)
    {
        startStep();
        nStep_ += n;
    }

    fiberCore::FlowSample sb;
    label hint = seed_;
    int k = 0;
    for (int q = 0; q < n; ++q)
    {
        const point pt(x[q].x(), x[q].y(), x[q].z());
        fiberCore::FlowSample& s = out[q];

        point at = pt;
        label celli = -1;
        label xf = -1;
        if (!a.perPoint() && nSeg_)
        {
            // The nearest segment, forward along the chain
            advanceToNearestSegment(x[q], k);
            celli = segmentCell(k);
            xf = segShift_[k];
            at = image(pt, xf);
            if (counting && segUncovered_[k])
            {
                uncovered();
            }
        }
        else
        {
            label fast = sampleFastPath(a, x[q], pt, hint, k, s, at, xf);
            if (fast < 0)
            {
                fast = sampleWalks(a, pt, hint, k, s, at, xf);
            }
            if (fast >= 0)
            {
                if (b)
                {
                    if (!b->sampleInCell(at, fast, sb))
                    {
                        b->sample(at, fast, sb);
                    }
                    blend(s, sb, wb);
                }
                rotateBack(s, xf);
                hint = fast;
                continue;
            }
            celli = locate(pt, hint, at, xf);
            if (celli < 0)
            {
                sampleNearestCell(a, b, wb, pt, counting, s, sb);
                continue;
            }
            hint = celli;
        }

        a.sample(at, celli, s);
        if (b)
        {
            b->sample(at, celli, sb);
            blend(s, sb, wb);
        }
        rotateBack(s, xf);
    }
}


// ************************************************************************* //
