/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    fiberSeed

Group
    grpPreProcessingUtilities

Description
    Puts fibers into a case: writes the fiber cloud at the start time,
    either read from a CSV of hinges (method csv) or generated: straight,
    non-overlapping fibers in a box, a cylinder or a cellZone, up to a
    number of fibers or a volume fraction (docs/fiberSeed.md).

    csv: one row per hinge, in order along each fiber (a fiber of N
    segments has N+1 rows):
    \verbatim
        fiberId,x,y,z
        0,0.001,0.002,0.0005
        0,0.0012,0.002,0.0005
        ...
    \endverbatim
    A header line is optional, '#' starts a comment. Rows of one fiber must
    be consecutive. Each segment becomes one particle at its centre.

    box, cylinder, cellZone: random sequential addition (RSA).
      1. Draw all fibers first: length L and diameter d from their
         distributions (seedDistribution) until there are count of them,
         or until their volume sum(pi d^2 L/4 + pi d^3/6) reaches
         volumeFraction times the region volume (the last fiber overshoots
         by less than its own volume). Each fiber has
         N = max(1, round(L/segmentLength)) (or nSegments) equal segments.
      2. Place them largest volume first (fiberId in that order): per
         trial a direction (seedOrientation), then a centre uniform among
         those that can hold the fiber (seedRegion), then the tests, the
         cheapest first: inside the region, no overlap with a placed fiber
         (axis-axis distance >= a_i + a_j, fiberPacker: O(1) per trial),
         axis ends and segment centres inside the mesh. A fiber is
         placed at its first trial that passes; its L and d are not
         redrawn, so the placed lengths follow the distribution.
      3. After maxAttempts failed trials for one fiber the packing is
         taken as saturated: FatalError stating the fibers placed, the
         volume fraction reached and the attempts (nothing is written).
    Denser than plain RSA (which saturates near phi rp ~ 2 for random 3-D
    orientations), keyword packing:
      - lattice (aligned, randomPlanar, histogram): the centre is snapped
        to a hexagonal lattice of lines of spacing d_max (1 + 1e-9)
        parallel to the direction (aligned), or to planes that far apart
        normal to the plane normal (planar); RSA then runs along the lines
        or in the planes.
      - relax: RSA until a fiber fails maxAttempts trials; that one and
        the rest go in overlapping (inside region and mesh, the least
        overlap of 20 random positions each); then sweeps
        over the overlapping fibers move each by 0.55 of its overlap push
        (and rotate it by its overlap torque, within the orientation's
        support) plus noise, or else randomly, keeping a move when the
        fiber's overlap energy sum (delta/(a_i + a_j))^2 falls, seen with
        radii inflated by 2 %; until no overlap is left (FatalError after
        relaxCoeffs/maxSweeps). The orientation distribution changes
        somewhat: the log prints the eigenvalues of <pp>.
      - grow (any orientation; denser random 3-D packings than relax):
        RSA of all fibers thinned to growCoeffs/startScale s0 of their
        diameters (full length; containment at the full size; each fiber
        keeps its drawn direction for growCoeffs/directionTries centre
        trials, so that a dense start does not select the directions
        that fit), then the diameters grow in steps s <- s (1 + g) to the drawn ones, and
        after each step a collective FIRE minimisation of the overlap
        energy sum delta^2/2 of all pairs at once (and a wall penalty;
        cellZone: moves that leave the zone are cut back) removes the
        overlaps (fiberGrowPacker); FatalError stating the fraction
        reached when it jams or growCoeffs/maxSweeps run out. Lengths,
        diameters and count are the drawn ones; the directions start
        from the orientation distribution and turn only as far as the
        relaxation needs: the log prints the eigenvalues of <pp>.

    The cloud is written with the case's writeFormat (ascii or binary):
    v1912's barycentric "coordinates" cannot be written by hand.

Usage
    fiberSeed [-case dir] [-dict file]

    system/fiberSeedDict, from a CSV:
    \verbatim
    cloud       fiberCloud;     // optional, default fiberCloud
    method      csv;
    csvCoeffs
    {
        file        "<constant>/fibers.csv";
        diameter    1e-5;       // [m]
    }
    \endverbatim

    Generated:
    \verbatim
    method          box;                    // box cylinder cellZone
    boxCoeffs       { min (0 0 0); max (1e-3 5e-4 5e-4); }
    // cylinderCoeffs  { p1 (0 0 0); p2 (1e-3 0 0); radius 2e-4; }
    // cellZoneCoeffs  { name fiberZone; }

    volumeFraction  0.1;                    // or: count 100;
    length          { distribution normal; mean 2e-4; sd 2e-5; }
    diameter        { distribution fixed; value 2e-5; }
    segmentLength   5e-5;                   // or: nSegments 4;
    orientation     { type randomPlanar; normal (0 0 1); }
    seed            7;
    \endverbatim

    \table
        Property       | Description                            | Required | Default
        cloud          | cloud name                             | no       | fiberCloud
        method         | csv box cylinder cellZone              | yes      |
        csvCoeffs/file | csv: the CSV of hinges                 | csv      |
        csvCoeffs/diameter | csv: fiber diameter [m]            | csv      |
        boxCoeffs/min, max | box corners [m]                    | box      |
        cylinderCoeffs/p1, p2, radius | cylinder axis ends, radius [m] | cylinder |
        cellZoneCoeffs/name | the cellZone                      | cellZone |
        count          | number of fibers (or volumeFraction)   | one of   |
        volumeFraction | fiber volume / region volume, (0, 1)   | the two  |
        length         | fiber length L (seedDistribution) [m]  | yes      |
        diameter       | fiber diameter d (seedDistribution) [m]| yes      |
        segmentLength  | target segment length [m] (or nSegments) | one of |
        nSegments      | segments per fiber                     | the two  |
        orientation    | seedOrientation                        | yes      |
        seed           | seed of the random stream              | no       | 1
        maxAttempts    | failed trials for one fiber before stopping | no  | 100000
        packing        | rsa, lattice (not random3D), relax, grow | no     | rsa
        relaxCoeffs/maxSweeps | relax: sweeps before stopping   | no       | 2000
        growCoeffs/maxSweeps | grow: FIRE iterations before stopping | no | 200000
        growCoeffs/startScale | grow: starting diameter scale s0 | no      | 0.3
        growCoeffs/maxGrowth | grow: largest step g of s         | no       | 0.02
        growCoeffs/growTolerance | grow: largest overlap/contact before a growth step | no | 0.02
        growCoeffs/logEvery | grow: log every so many iterations | no      | 1000
        growCoeffs/directionTries | grow: start RSA centre trials per direction | no | 1000
    \endtable
    The same seed and dictionary give the same cloud, bit for bit.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fiberCloud.H"
#include "IFstream.H"
#include "stringOps.H"
#include "MinMax.H"
#include "seedDistribution.H"
#include "seedOrientation.H"
#include "seedRegion.H"
#include "fiberPacker.H"
#include "fiberGrowPacker.H"
#include "readChoice.H"

#include <algorithm>
#include <chrono>
#include <numeric>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

enum class seedMethod { csv, box, cylinder, cellZone };

const Enum<seedMethod> seedMethodNames
({
    { seedMethod::csv, "csv" },
    { seedMethod::box, "box" },
    { seedMethod::cylinder, "cylinder" },
    { seedMethod::cellZone, "cellZone" },
});


enum class packingType { rsa, lattice, relax, grow };

const Enum<packingType> packingTypeNames
({
    { packingType::rsa, "rsa" },
    { packingType::lattice, "lattice" },
    { packingType::relax, "relax" },
    { packingType::grow, "grow" },
});


struct hingeRow
{
    label fiberId;
    point x;
    label lineNo;
};


// Read all rows of a CSV of fiberId,x,y,z
DynamicList<hingeRow> readHingeCsv(const fileName& file)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot open the fiber CSV file " << file << nl
            << exit(FatalError);
    }

    DynamicList<hingeRow> rows;
    string line;
    label lineNo = 0;
    while (is.getLine(line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != string::npos)
        {
            line.resize(hash);
        }
        const auto cols = stringOps::split(line, ',');
        if (cols.empty() || stringOps::trim(line).empty())
        {
            continue;
        }

        label id;
        scalar xyz[3];
        bool ok = cols.size() >= 4 && readLabel(stringOps::trim(cols[0].str()), id);
        for (direction d = 0; ok && d < 3; ++d)
        {
            ok = readScalar(stringOps::trim(cols[d + 1].str()), xyz[d]);
        }
        if (!ok)
        {
            if (rows.empty())
            {
                continue;   // the optional header
            }
            FatalErrorInFunction
                << file << " line " << lineNo << ": expected fiberId,x,y,z"
                << " but read '" << line.c_str() << "'" << nl
                << exit(FatalError);
        }
        rows.append({id, point(xyz[0], xyz[1], xyz[2]), lineNo});
    }
    return rows;
}


// method csv: the fibers of a CSV of hinges
void seedFromCsv
(
    const Time& runTime,
    const dictionary& seedDict,
    fiberCloud& fibers
)
{
    const dictionary& coeffs = seedDict.subDict("csvCoeffs");
    fileName csvFile(coeffs.get<fileName>("file"));
    csvFile.expand();
    if (!csvFile.isAbsolute())
    {
        csvFile = runTime.path()/csvFile;
    }
    const scalar d = coeffs.getCheck<scalar>("diameter", scalarMinMax::ge(SMALL));

    const DynamicList<hingeRow> rows(readHingeCsv(csvFile));

    labelHashSet seen;
    label start = 0;
    while (start < rows.size())
    {
        const label id = rows[start].fiberId;
        label end = start + 1;
        while (end < rows.size() && rows[end].fiberId == id)
        {
            ++end;
        }
        if (!seen.insert(id))
        {
            FatalErrorInFunction
                << csvFile << " line " << rows[start].lineNo
                << ": the rows of fiber " << id << " are not consecutive"
                << exit(FatalError);
        }
        if (end - start < 2)
        {
            FatalErrorInFunction
                << csvFile << " line " << rows[start].lineNo
                << ": fiber " << id << " has one hinge; a fiber needs two"
                << " or more" << exit(FatalError);
        }

        for (label h = start; h < end - 1; ++h)
        {
            const vector span(rows[h + 1].x - rows[h].x);
            const scalar l = mag(span);
            if (l < SMALL)
            {
                FatalErrorInFunction
                    << csvFile << " line " << rows[h + 1].lineNo
                    << ": fiber " << id << " has a segment of zero length"
                    << exit(FatalError);
            }
            const point c(0.5*(rows[h].x + rows[h + 1].x));
            if (!fibers.addSegment(c, id, h - start, span/l, l, d))
            {
                FatalErrorInFunction
                    << csvFile << " line " << rows[h].lineNo
                    << ": segment " << h - start << " of fiber " << id
                    << " has its centre " << c << " outside the mesh"
                    << exit(FatalError);
            }
        }
        start = end;
    }
}


// Capsule volume of a straight fiber
scalar fiberVolume(const scalar L, const scalar d)
{
    using constant::mathematical::pi;
    return pi*sqr(d)*L/4 + pi*pow3(d)/6;
}


// packing grow: thin fibers at random, grown to their size with a
// collective relaxation after each growth step (fiberGrowPacker)
void growPacking
(
    const dictionary& dict,
    const seedRegion& region,
    const seedMethod method,
    const seedOrientation& orientation,
    const scalarList& L,
    const scalarList& a,
    const labelList& nSeg,
    const label maxAttempts,
    const fiberGrowPacker::settings& growSet,
    seedRandom& rng,
    List<point>& centre,
    List<vector>& dir,
    long& nAttempts,
    long& nSweeps
)
{
    using oType = seedOrientation::orientationType;
    using Vector3 = fiberCore::Vector3;
    const label n = L.size();
    const auto toFoam = [](const Vector3& x)
    {
        return vector(x.x(), x.y(), x.z());
    };
    const auto toEigen = [](const vector& x)
    {
        return Vector3(x.x(), x.y(), x.z());
    };

    // Start: RSA of the thin fibers (radii times s0; full length, and
    // containment at the full size). Each fiber keeps its drawn direction
    // and only its centre is redrawn, for up to directionTries trials,
    // so that the accepted directions are the drawn ones: redrawing the
    // direction on every trial lets a dense start keep the directions
    // that fit between the neighbours (aligned; docs/fiberSeed.md)
    const label directionTries = growSet.directionTries;
    label nRedrawn = 0;
    {
        fiberPacker rsa(region.bounds(), L, a);
        for (label f = 0; f < n; ++f)
        {
            vector p(orientation.sample(rng));
            for (label tries = 1; ; ++tries)
            {
                ++nAttempts;
                if (tries % directionTries == 0)
                {
                    p = orientation.sample(rng);
                    ++nRedrawn;
                }
                point c;
                if
                (
                    region.sampleCentre(p, L[f], a[f], rng, c)
                 && region.contains(c, p, L[f], a[f])
                 && rsa.fits(f, c, p, growSet.s0)
                 && region.insideMesh(c, p, L[f], a[f], nSeg[f])
                )
                {
                    centre[f] = c;
                    dir[f] = p;
                    rsa.insert(f, c, p);
                    break;
                }
                if (tries >= maxAttempts)
                {
                    FatalErrorInFunction
                        << "packing grow: no room for fiber " << f
                        << " (L " << L[f] << ", d " << 2*a[f] << ") thinned"
                        << " to growCoeffs/startScale " << growSet.s0
                        << " after maxAttempts " << maxAttempts << " trials"
                        << " (RSA start): lower startScale" << nl
                        << "Nothing was written." << exit(FatalError);
                }
            }
        }
    }

    std::vector<double> Lv(L.begin(), L.end());
    std::vector<double> av(a.begin(), a.end());
    const boundBox& bb = region.bounds();
    fiberGrowPacker packer(Lv, av, toEigen(bb.min()), toEigen(bb.max()));
    for (label f = 0; f < n; ++f)
    {
        packer.c[f] = toEigen(centre[f]);
        packer.p[f] = toEigen(dir[f]);
    }

    // Containment at the full size throughout: box by clipping the centre
    // (exact projection for the direction), else the move is cut back
    const vector span(bb.span());
    const scalar margin = 1e-12*mag(span);
    const bool isBox = (method == seedMethod::box);
    const bool meshEachMove = (method == seedMethod::cellZone);
    const bool softWalls = !meshEachMove;
    const auto inside = [&](const label f, const vector& c, const vector& p)
    {
        return
            region.contains(c, p, L[f], a[f])
         && (!meshEachMove || region.insideMesh(c, p, L[f], a[f], nSeg[f]));
    };
    const auto constrain = [&]
    (
        const int f,
        Vector3& c,
        Vector3& p,
        const Vector3& c0,
        const Vector3& p0
    )
    {
        if (softWalls || inside(f, toFoam(c), toFoam(p)))
        {
            return false;
        }
        if (isBox)
        {
            for (const Vector3& q : {Vector3(p), p0})
            {
                Vector3 cc(c);
                bool ok = true;
                for (direction i = 0; i < 3; ++i)
                {
                    const scalar reach = a[f] + 0.5*L[f]*std::abs(q[i]) + margin;
                    const scalar lo = bb.min()[i] + reach;
                    const scalar hi = bb.max()[i] - reach;
                    if (lo > hi)
                    {
                        ok = false;
                        break;
                    }
                    cc[i] = std::min(std::max(cc[i], lo), hi);
                }
                if (ok && inside(f, toFoam(cc), toFoam(q)))
                {
                    c = cc;
                    p = q;
                    return true;
                }
            }
        }
        else if (inside(f, toFoam(c), toFoam(p0)))
        {
            p = p0;
            return true;
        }
        else if (inside(f, toFoam(c0), toFoam(p)))
        {
            c = c0;
            return true;
        }
        c = c0;
        p = p0;
        return true;
    };

    // Walls of the box and cylinder: a soft penalty on the axis ends (the
    // cellZone keeps the constraint above)
    fiberGrowPacker::wall walls;
    if (method == seedMethod::box)
    {
        const Vector3 lo(toEigen(bb.min()));
        const Vector3 hi(toEigen(bb.max()));
        walls = [&, lo, hi]
        (
            const int f,
            const Vector3& c,
            const Vector3& p,
            const double inflate,
            Vector3& F,
            Vector3& T
        )
        {
            const double r = inflate*a[f];
            double worst = 0;
            for (const double side : {-0.5, 0.5})
            {
                const Vector3 x(c + side*L[f]*p);
                Vector3 push(Vector3::Zero());
                for (direction i = 0; i < 3; ++i)
                {
                    push[i] =
                        std::max(0.0, lo[i] + r - x[i])
                      - std::max(0.0, x[i] - (hi[i] - r));
                    worst = std::max(worst, std::abs(push[i])/r);
                }
                F += push;
                T += (x - c).cross(push);
            }
            return worst;
        };
    }
    else if (method == seedMethod::cylinder)
    {
        const vector ax(region.cylinderAxis());
        const Vector3 axis(toEigen(ax));
        const Vector3 p1(toEigen(region.cylinderStart()));
        const double H = region.cylinderHeight();
        const double R = region.cylinderRadius();
        walls = [&, axis, p1, H, R]
        (
            const int f,
            const Vector3& c,
            const Vector3& p,
            const double inflate,
            Vector3& F,
            Vector3& T
        )
        {
            const double r = inflate*a[f];
            double worst = 0;
            for (const double side : {-0.5, 0.5})
            {
                const Vector3 x(c + side*L[f]*p);
                const double h = (x - p1).dot(axis);
                const Vector3 radial(x - p1 - h*axis);
                const double rho = radial.norm();
                const double hPush =
                    std::max(0.0, r - h) - std::max(0.0, h - (H - r));
                const double rPush = std::max(0.0, rho - (R - r));
                Vector3 push(hPush*axis);
                if (rPush > 0)
                {
                    push -= (rPush/rho)*radial;
                }
                worst = std::max(worst, std::max(std::abs(hPush), rPush)/r);
                F += push;
                T += (x - c).cross(push);
            }
            return worst;
        };
    }

    const oType type = orientation.type();
    const Vector3 axis(toEigen(orientation.axis()));
    const auto allowed = [&](const Vector3& p, const Vector3& w)
    {
        switch (type)
        {
            case oType::random3D:
                return Vector3(w - w.dot(p)*p);
            case oType::randomPlanar:
                return Vector3(w.dot(axis)*axis);
            default:
                return Vector3(Vector3::Zero());
        }
    };

    scalar vFull = 0;
    forAll(L, f)
    {
        vFull += fiberVolume(L[f], 2*a[f]);
    }
    const auto fractionAt = [&](const scalar s)
    {
        scalar v = 0;
        forAll(L, f)
        {
            v += fiberVolume(L[f], 2*s*a[f]);
        }
        return v/region.volume();
    };
    const auto log = [&]
    (
        const fiberGrowPacker::result& r,
        const double s,
        const double g,
        const size_t nPairs
    )
    {
        Info<< "    grow sweep " << r.sweeps << ": radius scale " << s
            << " (volume fraction " << fractionAt(s) << "), growth " << g
            << ", largest overlap " << r.maxOverlap << ", energy "
            << r.energy << ", pairs " << label(nPairs) << ", dt " << r.dt
            << ", constrained " << label(r.nConstrained) << endl;
    };

    Info<< "    grow from radius scale " << growSet.s0 << " (volume fraction "
        << fractionAt(growSet.s0) << "; " << nRedrawn << " directions"
        << " redrawn after " << directionTries << " trials)" << endl;
    const fiberGrowPacker::result r =
        packer.run(growSet, constrain, allowed, walls, log);
    nSweeps = r.sweeps;

    if (!r.done)
    {
        FatalErrorInFunction
            << "packing grow: the fibers jammed (or growCoeffs/maxSweeps "
            << growSet.maxSweeps << " ran out) at radius scale "
            << r.sReached << " of the drawn diameters, i.e. volume fraction "
            << fractionAt(r.sReached) << " of the target "
            << vFull/region.volume() << " after " << r.sweeps
            << " sweeps (" << r.steps << " growth steps)." << nl
            << "Lower the target, or raise growCoeffs/maxSweeps." << nl
            << "Nothing was written." << exit(FatalError);
    }

    for (label f = 0; f < n; ++f)
    {
        centre[f] = toFoam(packer.c[f]);
        dir[f] = toFoam(packer.p[f]);
        if (!region.contains(centre[f], dir[f], L[f], a[f]))
        {
            FatalErrorInFunction
                << "packing grow: fiber " << f << " at " << centre[f]
                << " sticks out of the region after the growth" << nl
                << "Nothing was written." << abort(FatalError);
        }
        if (!region.insideMesh(centre[f], dir[f], L[f], a[f], nSeg[f]))
        {
            FatalErrorInFunction
                << "packing grow: fiber " << f << " at " << centre[f]
                << " moved out of the mesh (the region must lie within the"
                << " mesh for packing grow with method "
                << seedMethodNames[method] << ")" << nl
                << "Nothing was written." << exit(FatalError);
        }
    }
    Info<< "    grown in " << r.sweeps << " sweeps, " << r.steps
        << " growth steps, " << r.builds << " pair-list builds; largest"
        << " overlap " << r.maxOverlap << " of the inflated contact" << endl;
}


// Methods box, cylinder, cellZone: random sequential addition
void seedRandomly
(
    const Time& runTime,
    const fvMesh& mesh,
    const dictionary& dict,
    const seedMethod method,
    fiberCloud& fibers
)
{
    const auto wallStart = std::chrono::steady_clock::now();
    const fileName casePath(runTime.path());

    const seedRegion region
    (
        mesh,
        dict,
        seedRegion::regionTypeNames.get(seedMethodNames[method])
    );
    const seedDistribution lengthDist(dict, "length", casePath);
    const seedDistribution diameterDist(dict, "diameter", casePath);
    const seedOrientation orientation(dict, casePath);
    using oType = seedOrientation::orientationType;

    const bool byCount = dict.found("count");
    if (byCount == dict.found("volumeFraction"))
    {
        FatalIOErrorInFunction(dict)
            << "Give exactly one of the keywords count and volumeFraction"
            << nl << exit(FatalIOError);
    }
    const bool bySegmentLength = dict.found("segmentLength");
    if (bySegmentLength == dict.found("nSegments"))
    {
        FatalIOErrorInFunction(dict)
            << "Give exactly one of the keywords segmentLength and nSegments"
            << nl << exit(FatalIOError);
    }
    const scalar segmentLength =
        bySegmentLength
      ? dict.getCheck<scalar>("segmentLength", scalarMinMax::ge(VSMALL))
      : 0;
    const label nSegmentsFixed =
        bySegmentLength ? 0 : dict.getCheck<label>("nSegments", labelMinMax::ge(1));

    const label seed = dict.getOrDefault<label>("seed", 1);
    const label maxAttempts =
        dict.getCheckOrDefault<label>("maxAttempts", 100000, labelMinMax::ge(1));
    const packingType packing =
        readChoice(packingTypeNames, dict, "packing", packingType::rsa);
    if
    (
        packing == packingType::lattice
     && orientation.type() == oType::random3D
    )
    {
        FatalIOErrorInFunction(dict)
            << "packing lattice needs an orientation of type aligned,"
            << " randomPlanar or histogram, not random3D" << nl
            << exit(FatalIOError);
    }
    const bool relax = (packing == packingType::relax);
    const bool grow = (packing == packingType::grow);
    const dictionary& growDict = dict.subOrEmptyDict("growCoeffs");
    fiberGrowPacker::settings growSet;
    if (grow)
    {
        growSet.maxSweeps = growDict.getCheckOrDefault<label>
        (
            "maxSweeps", 200000, labelMinMax::ge(1)
        );
        growSet.s0 = growDict.getCheckOrDefault<scalar>
        (
            "startScale", growSet.s0, scalarMinMax(1e-3, 1)
        );
        growSet.gMax = growDict.getCheckOrDefault<scalar>
        (
            "maxGrowth", growSet.gMax, scalarMinMax(1e-4, 0.5)
        );
        growSet.g0 = min(growSet.g0, growSet.gMax);
        growSet.growTol = growDict.getCheckOrDefault<scalar>
        (
            "growTolerance", growSet.growTol, scalarMinMax(1e-3, 0.5)
        );
        growSet.logEvery = growDict.getCheckOrDefault<label>
        (
            "logEvery", 1000, labelMinMax::ge(0)
        );
        growSet.directionTries = growDict.getCheckOrDefault<label>
        (
            "directionTries", growSet.directionTries, labelMinMax::ge(1)
        );
    }
    const label maxSweeps =
        relax
      ? dict.subOrEmptyDict("relaxCoeffs").getCheckOrDefault<label>
        (
            "maxSweeps", 2000, labelMinMax::ge(1)
        )
      : 0;

    Info<< region.describe().c_str() << nl
        << lengthDist.describe().c_str() << nl
        << diameterDist.describe().c_str() << nl
        << orientation.describe().c_str() << nl
        << "seed " << seed << ", maxAttempts " << maxAttempts
        << ", packing " << packingTypeNames[packing];
    if (relax)
    {
        Info<< " (maxSweeps " << maxSweeps << ")";
    }
    if (grow)
    {
        Info<< " (maxSweeps " << growSet.maxSweeps << ", startScale "
            << growSet.s0 << ", maxGrowth " << growSet.gMax << ")";
    }
    Info<< nl;

    seedRandom rng(static_cast<std::uint64_t>(seed));

    // 1. Draw the fibers
    DynamicList<scalar> Ldraw;
    DynamicList<scalar> ddraw;
    const auto drawOne = [&]()
    {
        Ldraw.append(lengthDist.sample(rng));
        ddraw.append(diameterDist.sample(rng));
        return fiberVolume(Ldraw.last(), ddraw.last());
    };
    scalar vTarget = 0;
    if (byCount)
    {
        const label count = dict.getCheck<label>("count", labelMinMax::ge(1));
        for (label i = 0; i < count; ++i)
        {
            vTarget += drawOne();
        }
    }
    else
    {
        const scalar phi =
            dict.getCheck<scalar>("volumeFraction", scalarMinMax(VSMALL, 1));
        // Far more fibers than any packing holds is a wrong unit
        const label maxFibers = 50000000;
        scalar v = 0;
        while (v < phi*region.volume())
        {
            v += drawOne();
            if (Ldraw.size() > maxFibers)
            {
                FatalIOErrorInFunction(dict)
                    << "volumeFraction " << phi << " of a region of "
                    << region.volume() << " m^3 needs over " << maxFibers
                    << " fibers: check the units of length and diameter"
                    << nl << exit(FatalIOError);
            }
        }
        vTarget = phi*region.volume();
    }
    const label n = Ldraw.size();

    // Largest volume first (stable: ties keep the order drawn)
    labelList order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](const label i, const label j)
        {
            return fiberVolume(Ldraw[i], ddraw[i]) > fiberVolume(Ldraw[j], ddraw[j]);
        }
    );
    scalarList L(n), a(n);
    labelList nSeg(n);
    scalar dMax = 0;
    forAll(order, f)
    {
        L[f] = Ldraw[order[f]];
        a[f] = 0.5*ddraw[order[f]];
        dMax = max(dMax, 2*a[f]);
        nSeg[f] =
            bySegmentLength
          ? max(label(1), label(std::round(L[f]/segmentLength)))
          : nSegmentsFixed;
    }

    scalar vDrawn = 0;
    forAll(L, f)
    {
        vDrawn += fiberVolume(L[f], 2*a[f]);
    }
    Info<< "Drew " << n << " fibers: volume fraction "
        << vDrawn/region.volume() << ", mean length " << sum(L)/n << " m"
        << nl << endl;

    // 2. Place them
    fiberPacker packer(region.bounds(), L, a);
    Info<< "Overlap grid " << packer.nCells() << " cells" << nl;

    // Lattice: lines (aligned) or planes (planar) of spacing just over dMax,
    // through a point a_max inside the lower bounding-box corner
    const scalar spacing = dMax*(1 + 1e-9);
    const point latticeOrigin(region.bounds().min() + vector::one*0.5*spacing);
    const vector axis(orientation.axis());
    vector e1(Zero), e2(Zero);
    {
        const vector t = (mag(axis.x()) < 0.9) ? vector(1, 0, 0) : vector(0, 1, 0);
        e1 = t - (t & axis)*axis;
        e1 /= mag(e1);
        e2 = axis ^ e1;
    }
    const auto snap = [&](const point& c)
    {
        const vector r(c - latticeOrigin);
        if (orientation.type() == oType::aligned)
        {
            // Hexagonal lattice in the (e1, e2) plane
            const scalar u = r & e1;
            const scalar v = r & e2;
            const scalar row = std::sqrt(3.0)/2*spacing;
            const scalar j = std::round(v/row);
            const scalar i = std::round((u - 0.5*j*spacing)/spacing);
            return point
            (
                c + ((i + 0.5*j)*spacing - u)*e1 + (j*row - v)*e2
            );
        }
        const scalar w = r & axis;
        return point(c + (std::round(w/spacing)*spacing - w)*axis);
    };

    List<point> centre(n, Zero);
    List<vector> dir(n, Zero);

    const auto accepted = [&](const label f, const point& c, const vector& p)
    {
        return
            region.contains(c, p, L[f], a[f])
         && packer.fits(f, c, p)
         && region.insideMesh(c, p, L[f], a[f], nSeg[f]);
    };
    const auto volumeFraction = [&](const label nPlaced)
    {
        scalar v = 0;
        for (label f = 0; f < nPlaced; ++f)
        {
            v += fiberVolume(L[f], 2*a[f]);
        }
        return v/region.volume();
    };

    long nSweepsGrow = 0;

    // RSA; with relax, the fibers from the first that finds no room on
    // go in overlapping: the least overlap energy of insertTrials
    // positions inside the region and mesh
    const label insertTrials = 20;
    long nAttempts = 0;
    label nRsa = n;
    const label logEvery = max(label(1), n/10);
    if (grow)
    {
        nRsa = 0;
        growPacking
        (
            dict, region, method, orientation, L, a, nSeg, maxAttempts,
            growSet, rng, centre, dir, nAttempts, nSweepsGrow
        );
    }
    for (label f = 0; f < (grow ? 0 : n); ++f)
    {
        if (f >= nRsa)
        {
            scalar best = GREAT;
            for (label trial = 0; trial < insertTrials || best == GREAT; ++trial)
            {
                ++nAttempts;
                const vector p(orientation.sample(rng));
                point c;
                vector F, T;
                if
                (
                    region.sampleCentre(p, L[f], a[f], rng, c)
                 && region.contains(c, p, L[f], a[f])
                 && region.insideMesh(c, p, L[f], a[f], nSeg[f])
                )
                {
                    const scalar E = packer.overlap(f, c, p, 1, F, T);
                    if (E < best)
                    {
                        best = E;
                        centre[f] = c;
                        dir[f] = p;
                    }
                }
                if (trial >= maxAttempts)
                {
                    FatalErrorInFunction
                        << "No position inside the region and mesh for"
                        << " fiber " << f << " (L " << L[f] << ", d "
                        << 2*a[f] << ") in maxAttempts " << maxAttempts
                        << " trials" << exit(FatalError);
                }
            }
            packer.insert(f, centre[f], dir[f]);
        }
        else
        {
            label tries = 0;
            while (true)
            {
                ++nAttempts;
                ++tries;
                const vector p(orientation.sample(rng));
                point c;
                if (region.sampleCentre(p, L[f], a[f], rng, c))
                {
                    if (packing == packingType::lattice)
                    {
                        c = snap(c);
                    }
                    if (accepted(f, c, p))
                    {
                        centre[f] = c;
                        dir[f] = p;
                        packer.insert(f, c, p);
                        break;
                    }
                }
                if (tries >= maxAttempts && relax)
                {
                    nRsa = f;
                    Info<< "    RSA found no room for fiber " << f
                        << " after " << maxAttempts << " trials at volume"
                        << " fraction " << volumeFraction(f) << ": the"
                        << " remaining " << n - f << " fibers go in"
                        << " overlapping, then relax" << endl;
                    break;
                }
                if (tries >= maxAttempts)
                {
                    FatalErrorInFunction
                        << "No room for fiber " << f << " (L " << L[f]
                        << ", d " << 2*a[f] << ") after maxAttempts "
                        << maxAttempts << " trials: placed " << f << " of "
                        << n << " fibers, volume fraction reached "
                        << volumeFraction(f) << " (target "
                        << vTarget/region.volume() << ") after "
                        << nAttempts << " attempts." << nl
                        << "The packing is saturated: lower the target,"
                        << " raise maxAttempts, or use packing lattice"
                        << " (aligned, planar) or relax." << nl
                        << "Nothing was written." << exit(FatalError);
                }
            }
            if (f == nRsa)
            {
                // This fiber starts the overlapping ones: put it in again
                --f;
                continue;
            }
        }
        if ((f + 1) % logEvery == 0 || f + 1 == n)
        {
            Info<< "    placed " << f + 1 << " of " << n
                << ", volume fraction " << volumeFraction(f + 1)
                << ", attempts " << nAttempts << endl;
        }
    }

    // Relaxation: each overlapping fiber moves by 0.55 of its overlap
    // push (and rotates by the overlap torque) plus noise, or else by a
    // random move, kept when its overlap energy falls (zero-temperature
    // descent of the total overlap energy); until no overlap remains.
    // The moves see radii inflated by 2 %, so that the descent need not
    // converge to the last digit: overlaps below 2 % of the inflated
    // contact distance are no real overlaps
    const scalar inflate = 1.02;
    label nSweeps = 0;
    scalar energy = 0;
    label nOverlapping = 0;
    if (relax)
    {
        const auto countOverlaps = [&]()
        {
            energy = 0;
            nOverlapping = 0;
            vector F, T;
            for (label f = 0; f < n; ++f)
            {
                packer.remove(f);
                const scalar E = packer.overlap(f, centre[f], dir[f], 1, F, T);
                packer.insert(f, centre[f], dir[f]);
                energy += 0.5*E;
                nOverlapping += (E > 0);
            }
        };
        countOverlaps();
        while (nOverlapping > 0)
        {
            if (nSweeps >= maxSweeps)
            {
                FatalErrorInFunction
                    << nOverlapping << " of " << n << " fibers still overlap"
                    << " after maxSweeps " << maxSweeps << " relaxation"
                    << " sweeps (overlap energy " << energy << "): the"
                    << " target volume fraction " << vTarget/region.volume()
                    << " was not reached. Plain RSA reached "
                    << volumeFraction(nRsa) << " (" << nRsa << " fibers)"
                    << " after " << nAttempts << " attempts." << nl
                    << "Lower the target or raise maxSweeps." << nl
                    << "Nothing was written." << exit(FatalError);
            }
            for (label f = 0; f < n; ++f)
            {
                packer.remove(f);
                vector F, T;
                const scalar E0 =
                    packer.overlap(f, centre[f], dir[f], inflate, F, T);
                if (E0 > 0)
                {
                    const scalar h = 0.5*L[f];
                    for (label trial = 0; trial < 2; ++trial)
                    {
                        // The push (first), else a random move of its size
                        const scalar size = mag(F) + 1e-3*a[f];
                        point c(centre[f] + 0.1*size*rng.normalVector());
                        vector p(dir[f]);
                        if (trial == 0)
                        {
                            c += 0.55*F;
                            p = orientation.rotate(p, (0.55/sqr(h))*T);
                        }
                        else
                        {
                            p = orientation.perturb(p, size/h, rng);
                        }
                        vector F1, T1;
                        if
                        (
                            region.contains(c, p, L[f], a[f])
                         && packer.overlap(f, c, p, inflate, F1, T1) < E0
                         && region.insideMesh(c, p, L[f], a[f], nSeg[f])
                        )
                        {
                            centre[f] = c;
                            dir[f] = p;
                            break;
                        }
                    }
                }
                packer.insert(f, centre[f], dir[f]);
            }
            ++nSweeps;
            countOverlaps();
            if (nSweeps % 20 == 0 || nOverlapping == 0)
            {
                Info<< "    relaxation sweep " << nSweeps << ": "
                    << nOverlapping << " fibers overlap, energy " << energy
                    << endl;
            }
        }
    }
    const scalar vPlaced = volumeFraction(n)*region.volume();

    // 3. The cloud
    symmTensor A(Zero);
    for (label f = 0; f < n; ++f)
    {
        const scalar l = L[f]/nSeg[f];
        for (label k = 0; k < nSeg[f]; ++k)
        {
            const point c(centre[f] + ((k + 0.5)*l - 0.5*L[f])*dir[f]);
            if (!fibers.addSegment(c, f, k, dir[f], l, 2*a[f]))
            {
                FatalErrorInFunction
                    << "Segment " << k << " of fiber " << f << " at " << c
                    << " passed the mesh test but is outside the mesh"
                    << abort(FatalError);
            }
        }
        A += sqr(dir[f]);
    }
    A /= n;

    const scalar seconds = std::chrono::duration<scalar>
    (
        std::chrono::steady_clock::now() - wallStart
    ).count();

    Info<< nl << "Placed " << n << " fibers, volume fraction "
        << vPlaced/region.volume() << " (target "
        << vTarget/region.volume() << "), attempts " << nAttempts;
    if (relax)
    {
        Info<< ", relaxation sweeps " << nSweeps;
    }
    if (grow)
    {
        Info<< ", growth sweeps " << nSweepsGrow;
    }
    Info<< ", seeding time " << seconds << " s" << nl
        << "Orientation tensor <pp> eigenvalues " << eigenValues(A) << nl;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write the fiber cloud at the start time: from a CSV of hinges, or"
        " non-overlapping random fibers in a box, cylinder or cellZone."
    );
    argList::noParallel();
    argList::addOption("dict", "file", "Alternative fiberSeedDict");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word dictName("fiberSeedDict");
    #include "setSystemMeshDictionaryIO.H"
    IOdictionary seedDict(dictIO);

    const word cloudName
    (
        seedDict.getOrDefault<word>("cloud", fiberCloud::defaultName)
    );
    const seedMethod method(readChoice(seedMethodNames, seedDict, "method"));

    fiberCloud fibers(mesh, cloudName, false);

    if (method == seedMethod::csv)
    {
        seedFromCsv(runTime, seedDict, fibers);
    }
    else
    {
        seedRandomly(runTime, mesh, seedDict, method, fibers);
    }

    Info<< "Seeded " << fibers.nFibers() << " fibers, " << fibers.size()
        << " segments, total length " << fibers.totalLength() << " m"
        << " into cloud " << cloudName << " at time " << runTime.timeName()
        << nl << endl;

    fibers.write();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
