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
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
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
    }
    else
    {
        // The patches of type "patch" with a mean outflow just inside
        const vectorField& C = mesh.cellCentres();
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
    }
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

    const dictionary* planes = dict.findDict("crossings");
    if (planes)
    {
        for (const entry& e : *planes)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(*planes)
                    << "crossings: " << e.keyword() << " is not a dictionary"
                    << " { point (x y z); normal (nx ny nz); }"
                    << exit(FatalIOError);
            }
            const dictionary& d = e.dict();
            const vector n(d.get<vector>("normal"));
            if (Foam::mag(n) < VSMALL)
            {
                FatalIOErrorInFunction(d)
                    << "crossings " << e.keyword() << ": normal is zero"
                    << exit(FatalIOError);
            }
            planeNames_.append(e.keyword());
            planePoints_.append(d.get<point>("point"));
            planeNormals_.append(n/Foam::mag(n));
        }
        crossed_.setSize(planeNames_.size());
        planeFiles_.setSize(planeNames_.size());
        Info<< "    crossing planes " << flatOutput(planeNames_) << nl;
    }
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
        const point& p0 = planePoints_[j];
        const vector& n = planeNormals_[j];
        bool any = false;
        for (int f = 0; f < all.nFibers(); ++f)
        {
            const label id = all.id[f];
            const auto old = before_.cfind(id);
            if (!old.found())
            {
                continue;
            }
            const point c = centre(all, f);
            const scalar a = (*old - p0) & n;
            const scalar b = (c - p0) & n;
            const label dir = (a < 0 && b >= 0) ? 1 : (a >= 0 && b < 0) ? -1 : 0;
            if (!dir || !crossed_[j].insert(2*id + (dir > 0)))
            {
                continue;
            }
            const point q = c - b*n;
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
