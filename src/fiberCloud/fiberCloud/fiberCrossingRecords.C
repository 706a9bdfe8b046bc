/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberCrossingRecords.H"
#include "flowProviderModel.H"
#include "OSspecific.H"
#include "wordRes.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::OFstream& Foam::fiberCrossingRecords::file
(
    PtrList<OFstream>& files,
    const label i,
    const word& n
)
{
    if (!files.set(i))
    {
        const Time& runTime = mesh_.time();
        const fileName dir
        (
            runTime.globalPath()/"postProcessing"/cloudName_
           /runTime.timeName(runTime.startTime().value())
        );
        mkDir(dir);
        files.set(i, new OFstream(dir/("crossings_" + n + ".csv")));
        files[i].precision(12);
        files[i]
            << "time,fiberId,x,y,z,contourLength,nSegments,direction" << nl;
    }
    return files[i];
}


Foam::point Foam::fiberCrossingRecords::centre
(
    const fiberCore::FiberSet& all,
    const int f
)
{
    const int N = all.nSegments(f);
    const int h0 = all.hingeBegin(f);
    fiberCore::Vector3 c = fiberCore::Vector3::Zero();
    for (int i = 0; i < N; ++i)
    {
        const int k = all.segBegin(f) + i;
        c += all.l[k]*(all.x[h0 + i] + 0.5*all.l[k]*all.p[k]);
    }
    c /= all.contourLength(f);
    return point(c.x(), c.y(), c.z());
}


Foam::wordRes Foam::fiberCrossingRecords::readOutlets
(
    const dictionary& dict,
    const flowProviderModel& flow,
    const scalar t
)
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    wordRes names;
    if (dict.readIfPresent("outletPatches", names))
    {
        for (const wordRe& w : names)
        {
            labelList ids;
            forAll(pbm, patchi)
            {
                if (w.match(pbm[patchi].name()))
                {
                    ids.append(patchi);
                }
            }
            if (ids.empty())
            {
                FatalIOErrorInFunction(dict)
                    << "outletPatches: " << w << " matches no patch of the"
                    << " mesh; its patches: " << flatOutput(pbm.names())
                    << exit(FatalIOError);
            }
            for (const label patchi : ids)
            {
                isOutlet_[patchi] = true;
            }
        }
        return names;
    }

    // The patches of type "patch" with a mean outflow just inside
    const vectorField& C = mesh_.cellCentres();
    flow.setFiber(labelUList(), nullptr, nullptr, nullptr);
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (pp.type() != polyPatch::typeName || pp.empty())
        {
            continue;
        }
        std::vector<fiberCore::Vector3> x(pp.size());
        const labelUList& owner = pp.faceCells();
        const vectorField::subField Cf = pp.faceCentres();
        forAll(pp, i)
        {
            const point q = Cf[i] + 0.1*(C[owner[i]] - Cf[i]);
            x[i] = fiberCore::Vector3(q.x(), q.y(), q.z());
        }
        std::vector<fiberCore::FlowSample> u(pp.size());
        flow.sample(x.data(), int(x.size()), t, u.data());
        const vectorField::subField Sf = pp.faceAreas();
        scalar flux = 0;
        scalar mag = 0;
        forAll(pp, i)
        {
            const vector U(u[i].u.x(), u[i].u.y(), u[i].u.z());
            flux += U & Sf[i];
            mag += Foam::mag(U)*Foam::mag(Sf[i]);
        }
        isOutlet_[patchi] = flux > 1e-9*mag;
    }
    return names;
}


void Foam::fiberCrossingRecords::readSurfaces(const dictionary& dict)
{
    const dictionary* surfaces = dict.findDict("crossings");
    if (!surfaces)
    {
        return;
    }
    for (const entry& e : *surfaces)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(*surfaces)
                << "crossings: " << e.keyword() << " is not a dictionary"
                << " { point (x y z); normal (nx ny nz); } or"
                << " { faceZone <name>; }" << exit(FatalIOError);
        }
        const dictionary& d = e.dict();
        planeNames_.append(e.keyword());
        if (d.found("faceZone"))
        {
            const word zoneName(d.get<word>("faceZone"));
            const label zonei = mesh_.faceZones().findZoneID(zoneName);
            if (zonei < 0)
            {
                FatalIOErrorInFunction(d)
                    << "crossings " << e.keyword() << ": no faceZone "
                    << zoneName << " in the mesh; its faceZones: "
                    << flatOutput(mesh_.faceZones().names()) << nl
                    << "Make one with topoSet (faceZoneSet)"
                    << exit(FatalIOError);
            }
            const faceZone& z = mesh_.faceZones()[zonei];
            boundBox bb(boundBox::invertedBox);
            for (const label facei : z)
            {
                bb.add(mesh_.points(), mesh_.faces()[facei]);
            }
            planeZones_.append(zonei);
            zoneBoxes_.append(bb);
            planePoints_.append(bb.centre());
            planeNormals_.append(Zero);
            continue;
        }
        const vector n(d.get<vector>("normal"));
        if (Foam::mag(n) < VSMALL)
        {
            FatalIOErrorInFunction(d)
                << "crossings " << e.keyword() << ": normal is zero"
                << exit(FatalIOError);
        }
        planePoints_.append(d.get<point>("point"));
        planeNormals_.append(n/Foam::mag(n));
        planeZones_.append(-1);
        zoneBoxes_.append(boundBox::invertedBox);
    }
    crossed_.setSize(planeNames_.size());
    planeFiles_.setSize(planeNames_.size());
    Info<< "    crossing surfaces " << flatOutput(planeNames_) << nl;
}


Foam::label Foam::fiberCrossingRecords::crossing
(
    const label j,
    const point& a,
    const point& b,
    point& q
) const
{
    if (planeZones_[j] < 0)
    {
        const scalar da = (a - planePoints_[j]) & planeNormals_[j];
        const scalar db = (b - planePoints_[j]) & planeNormals_[j];
        q = b - db*planeNormals_[j];
        return (da < 0 && db >= 0) ? 1 : (da >= 0 && db < 0) ? -1 : 0;
    }
    if (a == b || !zoneBoxes_[j].overlaps(boundBox(min(a, b), max(a, b))))
    {
        return 0;
    }
    // Each face: the path changes side of its plane at a point on it
    const faceZone& z = mesh_.faceZones()[planeZones_[j]];
    const pointField& pts = mesh_.points();
    forAll(z, i)
    {
        const label facei = z[i];
        const vector S = z.flipMap()[i] ? -mesh_.faceAreas()[facei]
          : mesh_.faceAreas()[facei];
        const point& c = mesh_.faceCentres()[facei];
        const scalar da = (a - c) & S;
        const scalar db = (b - c) & S;
        const label dir = (da < 0 && db >= 0) ? 1 : (da >= 0 && db < 0) ? -1 : 0;
        if (!dir)
        {
            continue;
        }
        const point p = a + (da/(da - db))*(b - a);
        const pointHit h = mesh_.faces()[facei].nearestPoint(p, pts);
        if (h.distance() <= 1e-9*Foam::sqrt(Foam::mag(S)))
        {
            q = p;
            return dir;
        }
    }
    return 0;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberCrossingRecords::fiberCrossingRecords
(
    const fvMesh& mesh,
    const word& cloudName,
    const dictionary& dict,
    const flowProviderModel& flow,
    const scalar t
)
:
    mesh_(mesh),
    cloudName_(cloudName),
    isOutlet_(mesh.boundaryMesh().size(), false),
    nExits_(mesh.boundaryMesh().size(), 0),
    patchFiles_(mesh.boundaryMesh().size())
{
    const wordRes names(readOutlets(dict, flow, t));
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    wordList outlets;
    forAll(pbm, patchi)
    {
        if (isOutlet_[patchi])
        {
            outlets.append(pbm[patchi].name());
        }
    }
    Info<< "    outlet patches " << flatOutput(outlets)
        << (names.size() ? " (outletPatches)" : " (type patch with outflow)")
        << nl;
    readSurfaces(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberCrossingRecords::beforeStep(const fiberCore::FiberSet& all)
{
    if (!planes())
    {
        return;
    }
    before_.clear();
    for (int f = 0; f < all.nFibers(); ++f)
    {
        before_.set(label(all.id[f]), centre(all, f));
    }
}


void Foam::fiberCrossingRecords::afterStep
(
    const fiberCore::FiberSet& all,
    const std::vector<outletExit>& exits,
    const scalar t
)
{
    if (!Pstream::master())
    {
        return;
    }
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    for (const outletExit& e : exits)
    {
        ++nExits_[e.patchi];
        OFstream& os = file(patchFiles_, e.patchi, pbm[e.patchi].name());
        os  << t << ',' << e.fiberId << ',' << e.place.x() << ','
            << e.place.y() << ',' << e.place.z() << ',' << e.length << ','
            << e.nSegments << ",1" << nl;
    }
    if (exits.size())
    {
        forAll(patchFiles_, i)
        {
            if (patchFiles_.set(i))
            {
                patchFiles_[i].flush();
            }
        }
    }
    if (!planes())
    {
        return;
    }
    forAll(planeNames_, j)
    {
        bool any = false;
        for (int f = 0; f < all.nFibers(); ++f)
        {
            const label id = all.id[f];
            const auto old = before_.cfind(id);
            if (!old.found())
            {
                continue;
            }
            point q;
            const label dir = crossing(j, *old, centre(all, f), q);
            if (!dir || !crossed_[j].insert(2*id + (dir > 0)))
            {
                continue;
            }
            OFstream& os = file(planeFiles_, j, planeNames_[j]);
            os  << t << ',' << id << ',' << q.x() << ',' << q.y() << ','
                << q.z() << ',' << all.contourLength(f) << ','
                << all.nSegments(f) << ',' << dir << nl;
            any = true;
        }
        if (any)
        {
            planeFiles_[j].flush();
        }
    }
}


void Foam::fiberCrossingRecords::writeCounts(Ostream& os) const
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    os  << "fibers left per outlet:";
    forAll(pbm, patchi)
    {
        if (isOutlet_[patchi])
        {
            os  << ' ' << pbm[patchi].name() << ' ' << nExits_[patchi];
        }
    }
}


// ************************************************************************* //
