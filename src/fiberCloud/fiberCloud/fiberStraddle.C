/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberStraddle.H"
#include "fiberChainMap.H"
#include "fiberChainOrder.H"
#include "fiberCloud.H"
#include "coreVectors.H"
#include "Map.H"
#include "PstreamBuffers.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- Scalars per segment record: the particle's fields (27), its
    //  original processor and id (the particle's identity in the written
    //  cloud), a point and a cell
    const label recordSize = 33;

    void pack(DynamicList<scalar>& b, const vector& v)
    {
        b.append(v.x());
        b.append(v.y());
        b.append(v.z());
    }

    vector unpack(const scalarList& b, label& i)
    {
        const vector v(b[i], b[i + 1], b[i + 2]);
        i += 3;
        return v;
    }

    //- The fields of s, then the point at and the cell (binary streams:
    //  an unknown hinge, NaN, goes as it is)
    void packSegment
    (
        DynamicList<scalar>& b,
        const fiberSegment& s,
        const point& at,
        const label cell
    )
    {
        b.append(scalar(s.fiberId()));
        b.append(scalar(s.segmentIndex()));
        pack(b, s.direction());
        b.append(s.length());
        b.append(s.diameter());
        pack(b, s.v());
        pack(b, s.w());
        pack(b, s.vHist());
        pack(b, s.wHist());
        b.append(scalar(s.hasHistory()));
        b.append(scalar(s.family()));
        b.append(scalar(s.familyIndex()));
        b.append(s.hingeAngle());
        pack(b, s.hinge());
        b.append(scalar(s.status()));
        b.append(scalar(s.origProc()));
        b.append(scalar(s.origId()));
        pack(b, at);
        b.append(scalar(cell));
    }

    //- A segment from a record at i (moved past it), at the point at in
    //  cell cell, or (at0, cell0) when cell0 >= 0
    fiberSegment* unpackSegment
    (
        const polyMesh& mesh,
        const scalarList& b,
        label& i,
        const point& at0,
        const label cell0,
        label& cell
    )
    {
        const label id = label(b[i]);
        const label index = label(b[i + 1]);
        i += 2;
        const vector p = unpack(b, i);
        const scalar l = b[i++];
        const scalar d = b[i++];
        const vector v = unpack(b, i);
        const vector w = unpack(b, i);
        const vector vHist = unpack(b, i);
        const vector wHist = unpack(b, i);
        const label hasHistory = label(b[i++]);
        const label family = label(b[i++]);
        const label familyIndex = label(b[i++]);
        const scalar hingeAngle = b[i++];
        const vector hinge = unpack(b, i);
        const label status = label(b[i++]);
        const label origProc = label(b[i++]);
        const label origId = label(b[i++]);
        const point at = unpack(b, i);
        cell = label(b[i++]);
        fiberSegment* s = cell0 >= 0
          ? new fiberSegment(mesh, at0, cell0, id, index, p, l, d)
          : new fiberSegment(mesh, at, cell, id, index, p, l, d);
        s->v() = v;
        s->w() = w;
        s->vHist() = vHist;
        s->wHist() = wHist;
        s->hasHistory() = hasHistory;
        s->family() = family;
        s->familyIndex() = familyIndex;
        s->hingeAngle() = hingeAngle;
        s->hinge() = hinge;
        s->status() = status;
        s->origProc() = origProc;
        s->origId() = origId;
        return s;
    }

    //- Split the sorted segments by into the fibers whose segment 0 is
    //  here (keep; first: fiber id -> index of its segment 0 in keep)
    //  and the others (guests, packed into mine); the number of guests
    template<class Ref>
    label splitGuests
    (
        const std::vector<Ref>& by,
        DynamicList<scalar>& mine,
        std::vector<Ref>& keep,
        Map<label>& first,
        std::vector<fiberSegment*>& guests
    )
    {
        keep.reserve(by.size());
        label nSent = 0;
        forEachChain
        (
            by,
            [](const Ref& r) { return r.fiberId; },
            [&](const label fiberId, const label b, const label e)
            {
                if (by[b].index != 0)
                {
                    for (label j = b; j < e; ++j)
                    {
                        const fiberSegment& s = *by[j].s;
                        packSegment(mine, s, s.position(), s.cell());
                        guests.push_back(by[j].s);
                        ++nSent;
                    }
                    return;
                }
                first.insert(fiberId, label(keep.size()));
                keep.insert(keep.end(), by.begin() + b, by.begin() + e);
            }
        );
        return nSent;
    }

    //- Send out[proc] to every other processor, receive theirs into in
    void swapLists
    (
        const List<DynamicList<scalar>>& out,
        List<scalarList>& in
    )
    {
        PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
        for (label proci = 0; proci < Pstream::nProcs(); ++proci)
        {
            if (proci != Pstream::myProcNo())
            {
                UOPstream os(proci, pb);
                os << out[proci];
            }
        }
        pb.finishedSends();
        in.setSize(Pstream::nProcs());
        for (label proci = 0; proci < Pstream::nProcs(); ++proci)
        {
            if (proci != Pstream::myProcNo())
            {
                UIPstream is(proci, pb);
                is >> in[proci];
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberStraddle::fiberStraddle(fiberChainMap& map)
:
    map_(map),
    cloud_(nullptr),
    nOwned_(0)
{}


Foam::fiberStraddle::~fiberStraddle()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::point Foam::fiberStraddle::centre(const int f, const int i) const
{
    // As scatter computes it
    const fiberCore::FiberSet& all = map_.fibers_;
    const int k = all.segBegin(f) + i;
    return toFoam(all.x[all.hingeBegin(f) + i])
      + 0.5*all.l[k]*toFoam(all.p[k]);
}


void Foam::fiberStraddle::locateDeferred()
{
    const label me = Pstream::myProcNo();
    const fiberCore::FiberSet& all = map_.fibers_;
    holderProc_.assign(all.nSegments(), -1);
    holderCell_.assign(all.nSegments(), -1);
    List<DynamicList<scalar>> ask(Pstream::nProcs());
    std::vector<label> askK;
    for (const int f : deferred_)
    {
        for (int i = 0; i < all.nSegments(f); ++i)
        {
            const int k = all.segBegin(f) + i;
            const point c = centre(f, i);
            const label celli = map_.locate(c, map_.cell_[k]);
            holderProc_[k] = celli >= 0 ? me : -2;
            holderCell_[k] = celli;
            if (celli < 0)
            {
                for (label proci = 0; proci < Pstream::nProcs(); ++proci)
                {
                    if (proci != me)
                    {
                        pack(ask[proci], c);
                    }
                }
                askK.push_back(k);
            }
        }
    }

    // The others answer with their cell of each point (-1: none)
    List<scalarList> asked;
    swapLists(ask, asked);
    List<DynamicList<scalar>> answer(Pstream::nProcs());
    forAll(asked, proci)
    {
        for (label i = 0; i + 2 < asked[proci].size();)
        {
            const point c = unpack(asked[proci], i);
            answer[proci].append(scalar(map_.locate(c, -1)));
        }
    }
    List<scalarList> answers;
    swapLists(answer, answers);
    forAll(answers, proci)
    {
        // The first processor (in rank order) that holds it
        forAll(answers[proci], j)
        {
            const label k = askK[j];
            if (answers[proci][j] >= 0 && holderProc_[k] == -2)
            {
                holderProc_[k] = proci;
                holderCell_[k] = label(answers[proci][j]);
            }
        }
    }
}


void Foam::fiberStraddle::stopNowhere(const int f, const int i) const
{
    const fiberCore::FiberSet& all = map_.fibers_;
    const int k = all.segBegin(f) + i;
    FatalErrorInFunction
        << "Fiber " << all.id[f] << " (across processors, solved by"
        << " processor " << Pstream::myProcNo() << "), segment " << i
        << ": in the step to time " << map_.mesh_.time().timeName()
        << (holderProc_[k] == -2
            ? " its centre " : " (a segment parked on a boundary face) ")
        << centre(f, i) << (holderProc_[k] == -2
            ? " lies in no processor's cells" : "")
        << ": it meets a boundary patch (cyclic, wall or outlet) while the"
        << " fiber lies across processors, which is not built yet"
        << " (docs/parallel.md)." << nl
        << "Decompose so that the processor cuts lie away from where fibers"
        << " meet boundary patches (a cyclic pair within one processor), or"
        << " run serially" << exit(FatalError);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberStraddle::exchange(Cloud<fiberSegment>& cloud)
{
    cloud_ = &cloud;
    proxies_.clear();
    proxyHolder_.clear();
    guests_.clear();
    const label me = Pstream::myProcNo();
    std::vector<fiberChainMap::segmentRef>& by = map_.byFiber_;

    // The segments of fibers without their segment 0 here: guests, sent
    // to every other processor; the owner takes them
    DynamicList<scalar> mine;
    std::vector<fiberChainMap::segmentRef> keep;
    Map<label> first;
    label nSent = splitGuests(by, mine, keep, first, guests_);
    List<DynamicList<scalar>> out(Pstream::nProcs(), mine);
    out[me].clear();
    List<scalarList> in;
    swapLists(out, in);

    label nTaken = 0;
    labelHashSet owned;
    forAll(in, proci)
    {
        const scalarList& buf = in[proci];
        for (label i = 0; i + recordSize <= buf.size();)
        {
            const auto it = first.cfind(label(buf[i]));
            if (!it.found())
            {
                i += recordSize;
                continue;
            }
            // A proxy at segment 0's particle (a valid place in this mesh;
            // the chain is built from its fields, not its position)
            const fiberSegment& s0 = *keep[it.val()].s;
            label cell = -1;
            fiberSegment* p =
                unpackSegment
                (
                    map_.mesh_, buf, i, s0.position(), s0.cell(), cell
                );
            proxyHolder_[p] = {proci, cell};
            proxies_.emplace_back(p);
            keep.push_back({p->fiberId(), p->segmentIndex(), p});
            owned.insert(p->fiberId());
            ++nTaken;
        }
    }
    reduce(nSent, sumOp<label>());
    reduce(nTaken, sumOp<label>());
    if (nSent != nTaken)
    {
        FatalErrorInFunction
            << "Cloud " << cloud.name() << ": " << nSent - nTaken
            << " segments belong to fibers whose segment 0 no processor holds"
            << " (a missing segment)" << exit(FatalError);
    }
    if (nSent && map_.rotational_)
    {
        FatalErrorInFunction
            << "Cloud " << cloud.name() << ": " << returnReduce
               (owned.size(), sumOp<label>())
            << " fibers lie across processors on a mesh with a rotational"
            << " cyclic: not built yet (docs/parallel.md). Decompose so that"
            << " no fiber is cut, or run serially" << exit(FatalError);
    }
    nOwned_ = owned.size();
    by.swap(keep);
    sortIntoChains
    (
        by,
        [](const fiberChainMap::segmentRef& r)
        {
            return chainKey(r.fiberId, r.index);
        }
    );
}


void Foam::fiberStraddle::afterGather()
{
    const label me = Pstream::myProcNo();
    const fiberCore::FiberSet& all = map_.fibers_;
    isProxy_.assign(all.nSegments(), 0);
    holderProc_.assign(all.nSegments(), -1);
    holderCell_.assign(all.nSegments(), -1);
    for (int k = 0; k < all.nSegments(); ++k)
    {
        isProxy_[k] = proxyHolder_.count(map_.segs_[k]) ? 1 : 0;
    }
    for (int f = 0; f < all.nFibers(); ++f)
    {
        if (!remote(f))
        {
            continue;
        }
        // Where the particles are (a sync right after this gather)
        for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
        {
            const auto it = proxyHolder_.find(map_.segs_[k]);
            holderProc_[k] = isProxy_[k] ? it->second.first : me;
            holderCell_[k] = isProxy_[k] ? it->second.second : map_.cell_[k];
        }
    }
}


bool Foam::fiberStraddle::remote(const int f) const
{
    const fiberCore::FiberSet& all = map_.fibers_;
    for (int k = all.segBegin(f); k < all.segBegin(f + 1); ++k)
    {
        if (isProxy_[k])
        {
            return true;
        }
    }
    return false;
}


std::vector<int> Foam::fiberStraddle::resolve()
{
    const label me = Pstream::myProcNo();
    const fiberCore::FiberSet& all = map_.fibers_;
    locateDeferred();
    std::vector<int> back;
    for (const int f : deferred_)
    {
        const int k0 = all.segBegin(f);
        const int N = all.nSegments(f);
        bool distributed = remote(f);
        label nowhere = -1;
        for (int i = 0; i < N; ++i)
        {
            const label h = holderProc_[k0 + i];
            distributed = distributed || (h >= 0 && h != me);
            if (nowhere < 0 && holderProc_[k0 + i] == -2)
            {
                nowhere = i;
            }
        }
        if (!distributed)
        {
            // Within this processor (or beyond a boundary patch): the
            // particle path, as in serial
            for (int i = 0; i < N; ++i)
            {
                holderProc_[k0 + i] = -1;
            }
            back.push_back(f);
            continue;
        }
        if (nowhere >= 0)
        {
            stopNowhere(f, nowhere);
        }
        for (int i = 0; i < N; ++i)
        {
            const fiberSegment& s = *map_.segs_[k0 + i];
            if (s.status() >= fiberCloud::statusOutlet)
            {
                holderProc_[k0 + i] = -3;
                stopNowhere(f, i);
            }
            if (holderProc_[k0 + i] == me)
            {
                map_.cell_[k0 + i] = holderCell_[k0 + i];
            }
        }
        // Its state stays in the FiberSet, its particles stale
        map_.live_[f] = 0;
    }
    deferred_.clear();
    return back;
}


bool Foam::fiberStraddle::any(const bool b)
{
    return returnReduce(b, orOp<bool>());
}


void Foam::fiberStraddle::sync()
{
    if (!cloud_)
    {
        return;
    }
    const label me = Pstream::myProcNo();
    const fiberCore::FiberSet& all = map_.fibers_;
    List<DynamicList<scalar>> out(Pstream::nProcs());
    std::vector<fiberSegment*> drop;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        const int k0 = all.segBegin(f);
        if
        (
            all.nSegments(f) == 0 || k0 >= int(holderProc_.size())
         || holderProc_[k0] < 0
        )
        {
            continue;
        }
        for (int i = 0; i < all.nSegments(f); ++i)
        {
            const int k = k0 + i;
            const point c = centre(f, i);
            fiberSegment& s = *map_.segs_[k];
            map_.writeSegment(f, i, k);
            if (holderProc_[k] == me)
            {
                if (isProxy_[k])
                {
                    for (std::unique_ptr<fiberSegment>& p : proxies_)
                    {
                        if (p.get() == &s)
                        {
                            cloud_->addParticle(p.release());
                        }
                    }
                }
                // As the serial sync places it (the walk found the cell)
                s.relocate(c, holderCell_[k]);
            }
            else
            {
                packSegment(out[holderProc_[k]], s, c, holderCell_[k]);
                if (!isProxy_[k])
                {
                    drop.push_back(&s);
                }
            }
        }
        map_.live_[f] = 1;
    }
    for (fiberSegment* s : guests_)
    {
        cloud_->deleteParticle(*s);
    }
    for (fiberSegment* s : drop)
    {
        cloud_->deleteParticle(*s);
    }
    guests_.clear();
    proxies_.clear();
    proxyHolder_.clear();
    isProxy_.assign(isProxy_.size(), 0);

    List<scalarList> in;
    swapLists(out, in);
    for (const scalarList& buf : in)
    {
        for (label i = 0; i + recordSize <= buf.size();)
        {
            label cell = -1;
            cloud_->addParticle
            (
                unpackSegment(map_.mesh_, buf, i, point::zero, -1, cell)
            );
        }
    }
}


// ************************************************************************* //
