/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberParallel.H"
#include "globalIndex.H"
#include "processorPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "wallPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "HashSet.H"
#include "Map.H"
#include "frozen.H"
#include "flowProviderModel.H"
#include "coreVectors.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- Work storage of the gathers (the records are written at once; a
    //  second cloud of the process reuses it after the first wrote)
    fiberCore::FiberSet& gatheredSet()
    {
        static fiberCore::FiberSet set;
        return set;
    }

    std::vector<fiberCrossingRecords::outletExit>& gatheredExitList()
    {
        static std::vector<fiberCrossingRecords::outletExit> exits;
        return exits;
    }

    void pack(DynamicList<scalar>& buf, const fiberCore::Vector3& v)
    {
        buf.append(v.x());
        buf.append(v.y());
        buf.append(v.z());
    }

    fiberCore::Vector3 unpack(const scalarList& buf, label& i)
    {
        const fiberCore::Vector3 v(buf[i], buf[i + 1], buf[i + 2]);
        i += 3;
        return v;
    }

    //- Every processor's list on the master (gatherList), the others
    //  keep theirs
    List<scalarList> gatherScalars(DynamicList<scalar>& mine)
    {
        List<scalarList> all(Pstream::nProcs());
        all[Pstream::myProcNo()].transfer(mine);
        Pstream::gatherList(all);
        return all;
    }

    //- The chains of one processor's packed set into set (fiber order:
    //  as packed)
    void appendFiber
    (
        const scalarList& buf,
        label i,
        fiberCore::FiberSet& set
    )
    {
        const long id = long(buf[i++]);
        const int N = int(buf[i++]);
        fiberCore::FiberMaterial m;
        m.d = buf[i++];
        m.E = buf[i++];
        m.sigmaU = buf[i++];
        for (int h = 0; h <= N; ++h)
        {
            set.x.push_back(unpack(buf, i));
        }
        for (int k = 0; k < N; ++k)
        {
            set.p.push_back(unpack(buf, i));
            set.l.push_back(buf[i++]);
            set.v.push_back(fiberCore::Vector3::Zero());
            set.w.push_back(fiberCore::Vector3::Zero());
            set.vHist.push_back(fiberCore::Vector3::Zero());
            set.wHist.push_back(fiberCore::Vector3::Zero());
        }
        set.hasHistory.push_back(0);
        set.dtHist.push_back(0);
        set.material.push_back(m);
        set.id.push_back(id);
        set.segOffset.push_back(set.segOffset.back() + N);
    }

    //- Stop (FatalIOError) if a fiber has segments on several processors
    //  (compared on the master, once at the start); the segments per
    //  processor, maxId the largest local fiber id
    labelList checkWhole
    (
        const Cloud<fiberSegment>& cloud,
        const dictionary& properties,
        const bool across,
        const string& why,
        label& maxId,
        label& nAcross
    )
    {
        // Every fiber on one processor: the ids of each, compared on the
        // master (once, at the start)
        labelHashSet ids;
        for (const fiberSegment& s : cloud)
        {
            ids.insert(s.fiberId());
            maxId = max(maxId, s.fiberId());
        }
        List<labelList> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = ids.sortedToc();
        Pstream::gatherList(all);
        DynamicList<label> bad;
        labelList nSeg(Pstream::nProcs(), 0);
        nSeg[Pstream::myProcNo()] = cloud.size();
        Pstream::gatherList(nSeg);
        label nBad = 0;
        if (Pstream::master())
        {
            Map<label> where;
            forAll(all, proci)
            {
                for (const label id : all[proci])
                {
                    const auto it = where.cfind(id);
                    if (!it.found())
                    {
                        where.insert(id, proci);
                    }
                    else if (++nBad <= 10)
                    {
                        bad.append(id);
                        bad.append(it.val());
                        bad.append(proci);
                    }
                }
            }
        }
        Pstream::scatter(bad);
        Pstream::scatter(nBad);
        nAcross = nBad;
        if (nBad && !across)
        {
            FatalIOErrorInFunction(properties)
                << "Cloud " << cloud.name() << " at time "
                << cloud.pMesh().time().timeName() << ": " << nBad
                << " fibers have segments on more than one processor:";
            for (label i = 0; i < bad.size(); i += 3)
            {
                FatalIOError
                    << nl << "    fiber " << bad[i] << " on processors "
                    << bad[i + 1] << " and " << bad[i + 2];
            }
            FatalIOError
                << nl << why.c_str() << ": decompose so that no fiber is cut"
                << " (method simple or hierarchical, with the cuts between the"
                << " fibers), or run serially" << exit(FatalIOError);
        }
        return nSeg;
    }
}


namespace
{
    using namespace Foam;

    //- Per wall patch: its name, its box over all processors and whether
    //  this processor holds faces of it; this processor's mesh box
    //  (checkWallReach, after the contact law's cut-off is known)
    struct wallReach
    {
        DynamicList<word> names;
        DynamicList<boundBox> boxes;
        DynamicList<bool> here;
        boundBox mesh;
    };

    //- Per axis: the span of the translational cyclic patches' points
    //  (-1: none), the same in serial and in any decomposition
    FixedList<scalar, 3>& periodicSpans()
    {
        static FixedList<scalar, 3> spans(-1);
        return spans;
    }

    void recordPeriodicSpans(const polyMesh& mesh)
    {
        // The extreme coordinates of the points are exact (no sums), so
        // every processor and the serial run find the same period
        FixedList<scalar, 3> lo(GREAT);
        FixedList<scalar, 3> hi(-GREAT);
        for (const polyPatch& pp : mesh.boundaryMesh())
        {
            const auto* cpp = isA<cyclicPolyPatch>(pp);
            if
            (
                !cpp || isA<processorPolyPatch>(pp) || !cpp->parallel()
             || !cpp->separated() || cpp->separation().empty()
            )
            {
                continue;
            }
            const vector& t = cpp->separation()[0];
            const direction k = findMax(cmptMag(t));
            if (mag(t) - mag(t[k]) > 1e-9*mag(t))
            {
                continue;
            }
            for (const point& x : pp.localPoints())
            {
                lo[k] = min(lo[k], x[k]);
                hi[k] = max(hi[k], x[k]);
            }
        }
        for (direction k = 0; k < 3; ++k)
        {
            reduce(lo[k], minOp<scalar>());
            reduce(hi[k], maxOp<scalar>());
            periodicSpans()[k] = hi[k] > lo[k] ? hi[k] - lo[k] : -1;
        }
    }

    wallReach& wallReachData()
    {
        static wallReach data;
        return data;
    }

    //- Record the wall patches for checkWallReach
    void recordWalls(const polyMesh& mesh)
    {
        wallReach& r = wallReachData();
        r = wallReach();
        r.mesh = boundBox(mesh.points(), false);
        for (const polyPatch& pp : mesh.boundaryMesh())
        {
            if (!isA<wallPolyPatch>(pp))
            {
                continue;
            }
            boundBox b(boundBox::invertedBox);
            if (pp.size())
            {
                b = boundBox(pp.localPoints(), false);
            }
            reduce(b.min(), minOp<point>());
            reduce(b.max(), maxOp<point>());
            r.names.append(pp.name());
            r.boxes.append(b);
            r.here.append(pp.size() > 0);
        }
    }

    //- The sub-model name of an entry of the cloud's properties
    word modelOf(const dictionary& properties, const word& entry)
    {
        return properties.isDict(entry)
          ? properties.subDict(entry).getOrDefault<word>("model", "none")
          : word("none");
    }

    //- Contacts across processors (stage 3, fiberHalo.H): stop what is
    //  not built
    void checkContacts
    (
        const Cloud<fiberSegment>& cloud,
        const dictionary& properties
    )
    {
        const word& name = cloud.name();
        const polyMesh& mesh = cloud.pMesh();
        const word breakage(modelOf(properties, "breakage"));
        const word wall(modelOf(properties, "wall"));
        string why;
        if (breakage != "none")
        {
            why = "breakage " + breakage + " (keyword breakage) with"
                " contacts does not run in parallel yet: the split families'"
                " end test needs all pieces of a family on one processor";
        }
        else if (wall == "wallPatches")
        {
            why = "wall contacts with wallPatches (keyword wall) do not run"
                " in parallel yet: a segment near a wall face of another"
                " processor would not see it (use wallPlanes for flat walls)";
        }
        bool cyclicCut = false;
        bool wallSplit = false;
        word wallName;
        for (const polyPatch& pp : mesh.boundaryMesh())
        {
            cyclicCut = cyclicCut || isA<processorCyclicPolyPatch>(pp);
        }
        reduce(cyclicCut, orOp<bool>());
        for (const polyPatch& pp : mesh.boundaryMesh())
        {
            // (the same patches, in the same order, on every processor)
            const label nHolding =
                returnReduce(label(pp.size() > 0), sumOp<label>());
            if (isA<wallPolyPatch>(pp) && nHolding > 1 && !wallSplit)
            {
                wallSplit = true;
                wallName = pp.name();
            }
        }
        if (why.empty() && cyclicCut)
        {
            why = "a cyclic patch pair is cut by the decomposition"
                " (processorCyclic): the contacts across it are not searched"
                " in parallel; decompose such that each cyclic pair lies"
                " within one processor";
        }
        if (wall == "wallPlanes")
        {
            recordWalls(mesh);
        }
        if (why.empty() && wall == "wallPlanes" && wallSplit)
        {
            why = "wall patch " + wallName + " has faces on more than one"
                " processor: wallPlanes would place its planes from each"
                " processor's faces only (another point of the plane in"
                " round-off, or no plane on a processor without faces);"
                " decompose such that each wall patch lies on one processor,"
                " or make one patch per flat wall";
        }
        if (!why.empty())
        {
            FatalIOErrorInFunction(properties)
                << "Cloud " << name << ": " << why.c_str() << nl
                << "Run the case serially, or decompose it otherwise"
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::label Foam::fiberParallel::start
(
    const Cloud<fiberSegment>& cloud,
    const dictionary& properties,
    const bool contacts,
    const label nextFiberId,
    const bool across
)
{
    if (contacts)
    {
        // (serial too: the serial and parallel neighbour search's period)
        recordPeriodicSpans(cloud.pMesh());
    }
    if (!Pstream::parRun())
    {
        return nextFiberId;
    }
    const word& name = cloud.name();
    if (contacts)
    {
        checkContacts(cloud, properties);
    }
    if (properties.found("crossings"))
    {
        FatalIOErrorInFunction(properties)
            << "Cloud " << name << ": crossing records (keyword crossings)"
            << " are not written in parallel yet (the master would see its"
            << " own fibers only)." << nl
            << "Run the case serially, or without crossings"
            << exit(FatalIOError);
    }

    // Fibers across processors: the owner samples the whole flow (an
    // analytic flow, a frozen or timeSeries flow case read whole); the live
    // provider holds the solver's fields of this processor's mesh only
    const word model
    (
        properties.isDict("flowProvider")
      ? properties.subDict("flowProvider").getOrDefault<word>("model", "")
      : word::null
    );
    const bool live = model == "live";
    const string why
    (
        live
      ? "The live flow provider (the function object in a parallel solver)"
        " samples the solver's fields on each processor's own mesh, so a"
        " fiber across processors cannot be sampled by its owner (not built:"
        " docs/parallel.md)"
      : "Fibers across processors run on the persistent data path of a 3-D"
        " mesh only (docs/parallel.md); this run takes the particle path (a"
        " 2-D mesh, or dataPath particles)"
    );
    label maxId = -1;
    label nAcross = 0;
    const labelList nSeg
    (
        checkWhole(cloud, properties, across && !live, why, maxId, nAcross)
    );
    Info<< "fiberCloud " << name << ": parallel run on "
        << Pstream::nProcs() << " processors, segments per processor "
        << flatOutput(nSeg) << ", ";
    if (nAcross)
    {
        Info<< nAcross << " fibers across processors (each solved by the"
            << " processor of its segment 0; docs/parallel.md)" << nl << endl;
    }
    else
    {
        Info<< "every fiber on one processor (each solves its own fibers as"
            << " in serial; docs/parallel.md)" << nl << endl;
    }
    return returnReduce(max(maxId + 1, nextFiberId), maxOp<label>());
}


void Foam::fiberParallel::checkFlowCase
(
    const dictionary& properties,
    const fvMesh& mesh
)
{
    if (!Pstream::parRun() || !properties.isDict("flowProvider"))
    {
        return;
    }
    const dictionary& fp = properties.subDict("flowProvider");
    const word model(fp.getOrDefault<word>("model", word::null));
    if ((model != "frozen" && model != "timeSeries") || !fp.isDict(model + "Coeffs"))
    {
        return;
    }
    const dictionary& coeffs = fp.subDict(model + "Coeffs");
    const fileName dir(flowProviderModels::flowCaseDir(coeffs, mesh));
    if (flowCaseParts::decomposed(coeffs, dir))
    {
        // Stage 2' (flowCaseParts.H): each processor its own part, checked
        // here before any mesh is read (timeSeries stops in its
        // constructor: not built)
        if (model == "frozen")
        {
            flowCaseParts::checkParts(coeffs, dir, mesh);
            Info<< "    parallel run: each processor reads its own part"
                << " (processorN) of the decomposed flow case " << dir
                << " (decomposed like the fiber case: checked)" << nl;
        }
        return;
    }
    if (!isDir(dir/"constant"/"polyMesh"))
    {
        FatalIOErrorInFunction(coeffs)
            << "Parallel run: the flow case " << dir << " (keyword case) has"
            << " no constant/polyMesh"
            << (isDir(dir/"processor0") ? " (it is decomposed only)" : "")
            << ", and keyword decomposed false makes every processor read it"
            << " whole." << nl
            << "Reconstruct it (reconstructPar -case " << dir << "), or"
            << " remove decomposed false (each processor then reads its own"
            << " part, decomposed like the fiber case)" << exit(FatalIOError);
    }
    Info<< "    parallel run: every processor reads the whole flow case "
        << dir << " (undecomposed: each sample as in serial)" << nl;
}


void Foam::fiberParallel::checkProcessorFace
(
    const fiberSegment& s,
    const polyMesh& mesh,
    const point& c
)
{
    if (!Pstream::parRun())
    {
        return;
    }
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const label patchi = pbm.whichPatch(s.face());
    if (patchi < 0 || !isA<processorPolyPatch>(pbm[patchi]))
    {
        return;
    }
    const processorPolyPatch& pp =
        refCast<const processorPolyPatch>(pbm[patchi]);
    FatalErrorInFunction
        << "Fiber " << s.fiberId() << ", segment " << s.segmentIndex()
        << ": in the step to time " << mesh.time().timeName()
        << " its centre " << c << " moves from processor "
        << Pstream::myProcNo() << " across the processor patch "
        << pp.name() << " into processor " << pp.neighbProcNo() << "." << nl
        << "A segment tracked across a processor patch is not built: on the"
        << " particle path (a 2-D mesh, or dataPath particles), or through a"
        << " processorCyclic patch (a cyclic pair cut by the decomposition);"
        << " the persistent path of a 3-D mesh runs fibers across processor"
        << " cuts (docs/parallel.md). Decompose so that each fiber stays"
        << " within one processor for the whole run (and each cyclic pair"
        << " within one processor), or run serially" << exit(FatalError);
}


fiberCore::SolveStatus Foam::fiberParallel::stepFiber
(
    fiberCore::FiberStepper& stepper,
    fiberCore::FiberSet& all,
    const int f,
    const fiberCore::FlowField& flow,
    const scalar t0,
    const scalar dt,
    const fiberCore::SegmentLoads* loads,
    const flowProviderModel& provider
)
{
    const label before = provider.nOutside();
    const fiberCore::SolveStatus st =
        stepper.stepFiber(all, f, flow, t0, dt, loads);
    const label after = provider.nOutside();
    if (!Pstream::parRun() || after == before)
    {
        return st;
    }
    const long fiberId = all.id[f];
    FatalErrorInFunction
        << "Fiber " << fiberId << ", step from"
        << " time " << t0 << ": " << after - before << " flow samples lie"
        << " outside the flow mesh of processor " << Pstream::myProcNo()
        << " (beyond a processor boundary, or outside the domain)." << nl
        << "Samples on other processors are not exchanged yet"
        << " (docs/parallel.md): decompose so that each fiber stays away"
        << " from the processor boundaries, or run serially"
        << exit(FatalError);
    return st;
}


Foam::scalar Foam::fiberParallel::periodicSpan(const direction k)
{
    return periodicSpans()[k];
}


void Foam::fiberParallel::checkWallReach
(
    const word& cloudName,
    const scalar reach
)
{
    if (!Pstream::parRun())
    {
        return;
    }
    // A processor without faces of a wall patch has no plane of it: its
    // own segments (proxies up to a fiber length from its cells) must
    // stay out of the wall's reach
    const wallReach& r = wallReachData();
    label bad = -1;
    forAll(r.names, i)
    {
        scalar gap2 = 0;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            const scalar g = max
            (
                r.boxes[i].min()[d] - r.mesh.max()[d],
                r.mesh.min()[d] - r.boxes[i].max()[d]
            );
            gap2 += sqr(max(g, scalar(0)));
        }
        if (!r.here[i] && r.boxes[i].valid() && gap2 <= sqr(reach))
        {
            bad = i;
            break;
        }
    }
    if (returnReduce(bad, maxOp<label>()) >= 0)
    {
        FatalErrorInFunction
            << "Cloud " << cloudName << ": wallPlanes with contacts in"
            << " parallel: processor " << Pstream::myProcNo()
            << (bad >= 0 ? " holds no face of wall patch " : " or another")
            << (bad >= 0 ? r.names[bad] : word("processor lacks a wall patch"))
            << " but its segments may come within the longest fiber plus"
            << " the contact cut-off (" << reach << " m) of it: it would"
            << " not see that wall." << nl
            << "Decompose such that each processor holds faces of every wall"
            << " within that distance of its cells, or run serially"
            << exit(FatalError);
    }
}


void Foam::fiberParallel::reduceCounts(fiberProgressLog::counts& c)
{
    if (!Pstream::parRun())
    {
        return;
    }
    reduce(c.nFibers, sumOp<label>());
    reduce(c.nSegments, sumOp<label>());
    reduce(c.nContacts, sumOp<label>());
    reduce(c.nFiberContacts, sumOp<label>());
    reduce(c.nWallContacts, sumOp<label>());
    reduce(c.nListBuilds, maxOp<label>());
    reduce(c.nBroken, sumOp<label>());
    reduce(c.maxHingeAngle, maxOp<scalar>());
    reduce(c.nRemoved, sumOp<label>());
    reduce(c.nOutside, sumOp<label>());
    reduce(c.nParked, sumOp<label>());
    reduce(c.nEverParked, sumOp<label>());
}


const fiberCore::FiberSet& Foam::fiberParallel::gathered
(
    const fiberCore::FiberSet& local
)
{
    if (!Pstream::parRun())
    {
        return local;
    }
    // id, N, d, E, sigmaU, the hinges, then direction and length per
    // segment: the values, not rebuilt (records bit for bit as serial)
    DynamicList<scalar> mine;
    for (int f = 0; f < local.nFibers(); ++f)
    {
        const int N = local.nSegments(f);
        mine.append(scalar(local.id[f]));
        mine.append(scalar(N));
        mine.append(local.material[f].d);
        mine.append(local.material[f].E);
        mine.append(local.material[f].sigmaU);
        for (int h = 0; h <= N; ++h)
        {
            pack(mine, local.x[local.hingeBegin(f) + h]);
        }
        for (int k = local.segBegin(f); k < local.segBegin(f + 1); ++k)
        {
            pack(mine, local.p[k]);
            mine.append(local.l[k]);
        }
    }
    const List<scalarList> all(gatherScalars(mine));

    fiberCore::FiberSet& set = gatheredSet();
    set = fiberCore::FiberSet();
    if (!Pstream::master())
    {
        return set;
    }
    // (id, processor, start) of every fiber, in id order: the serial
    // gather's order
    struct entry { long id; label proci; label start; };
    std::vector<entry> fibers;
    forAll(all, proci)
    {
        const scalarList& buf = all[proci];
        label i = 0;
        while (i < buf.size())
        {
            const int N = int(buf[i + 1]);
            fibers.push_back({long(buf[i]), label(proci), i});
            i += 5 + 3*(N + 1) + 4*N;
        }
    }
    std::sort
    (
        fibers.begin(), fibers.end(),
        [](const entry& a, const entry& b) { return a.id < b.id; }
    );
    for (const entry& e : fibers)
    {
        appendFiber(all[e.proci], e.start, set);
    }
    set.nextId = local.nextId;
    return set;
}


const std::vector<Foam::fiberCrossingRecords::outletExit>&
Foam::fiberParallel::gatheredExits
(
    const std::vector<fiberCrossingRecords::outletExit>& local
)
{
    if (!Pstream::parRun())
    {
        return local;
    }
    std::vector<fiberCrossingRecords::outletExit>& out = gatheredExitList();
    out.clear();
    if (returnReduce(label(local.size()), sumOp<label>()) == 0)
    {
        return out;
    }
    DynamicList<scalar> mine;
    for (const fiberCrossingRecords::outletExit& e : local)
    {
        mine.append(scalar(e.fiberId));
        mine.append(scalar(e.patchi));
        mine.append(e.place.x());
        mine.append(e.place.y());
        mine.append(e.place.z());
        mine.append(e.length);
        mine.append(scalar(e.nSegments));
    }
    const List<scalarList> all(gatherScalars(mine));
    if (Pstream::master())
    {
        // (the patches before the processor patches are the same on
        // every processor: decomposePar keeps their order)
        for (const scalarList& buf : all)
        {
            for (label i = 0; i + 6 < buf.size(); i += 7)
            {
                out.push_back
                ({
                    label(buf[i]), label(buf[i + 1]),
                    point(buf[i + 2], buf[i + 3], buf[i + 4]),
                    buf[i + 5], label(buf[i + 6])
                });
            }
        }
    }
    return out;
}


Foam::label Foam::fiberParallel::afterBreakage
(
    fiberCore::FiberSet& all,
    const long firstNew,
    const label nCuts,
    std::vector<fiberCore::HingeCut>& cuts
)
{
    if (!Pstream::parRun())
    {
        return nCuts;
    }
    // The new ids of processor p: base + offset(p) + j, the offsets of the
    // counts in processor order (globalIndex): unique over processors
    const label base = returnReduce(label(firstNew), maxOp<label>());
    const globalIndex gi(label(all.nextId - firstNew));
    const long shift = long(base + gi.offset(Pstream::myProcNo())) - firstNew;
    const auto remap = [&](const long id)
    {
        return id >= firstNew ? id + shift : id;
    };
    for (long& id : all.id)
    {
        id = remap(id);
    }
    all.nextId = long(base) + gi.size();

    // The cut records on the master (in processor order)
    DynamicList<scalar> mine;
    for (fiberCore::HingeCut& c : cuts)
    {
        c.parentId = remap(c.parentId);
        c.childIds[0] = remap(c.childIds[0]);
        c.childIds[1] = remap(c.childIds[1]);
        mine.append(scalar(c.parentId));
        mine.append(scalar(c.childIds[0]));
        mine.append(scalar(c.childIds[1]));
        mine.append(scalar(c.hinge));
        mine.append(c.theta);
        mine.append(c.thetaCrit);
        pack(mine, c.x);
    }
    const label nAll = returnReduce(nCuts, sumOp<label>());
    if (nAll == 0)
    {
        return 0;
    }
    const List<scalarList> bufs(gatherScalars(mine));
    cuts.clear();
    if (Pstream::master())
    {
        for (const scalarList& buf : bufs)
        {
            for (label i = 0; i + 8 < buf.size();)
            {
                fiberCore::HingeCut c;
                c.parentId = long(buf[i]);
                c.childIds[0] = long(buf[i + 1]);
                c.childIds[1] = long(buf[i + 2]);
                c.hinge = int(buf[i + 3]);
                c.theta = buf[i + 4];
                c.thetaCrit = buf[i + 5];
                i += 6;
                c.x = unpack(buf, i);
                cuts.push_back(c);
            }
        }
    }
    return nAll;
}


Foam::label Foam::fiberParallel::sum(const label n)
{
    return Pstream::parRun() ? returnReduce(n, sumOp<label>()) : n;
}


Foam::scalar Foam::fiberParallel::minimum(const scalar x)
{
    return Pstream::parRun() ? returnReduce(x, minOp<scalar>()) : x;
}


// ************************************************************************* //
