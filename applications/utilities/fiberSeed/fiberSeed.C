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
    Classes: fiberRandomSeeder reads the dictionary, draws the fibers and
    fills the cloud; fiberRsaSeeder places them for packing rsa, lattice
    and relax, fiberGrowSeeder for grow (with fiberGrowPacker); fiberPacker
    is the overlap test of both; seedRegion, seedDistribution and
    seedOrientation are the dictionary's parts.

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
#include "fiberRandomSeeder.H"
#include "readChoice.H"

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

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write the fiber cloud at the start time: from a CSV of hinges, or"
        " non-overlapping random fibers in a box, cylinder or cellZone."
    );
    // Seeding runs on the undecomposed case (the seeders need the whole
    // mesh and every fiber placed so far); decomposePar then carries the
    // cloud to the processors (docs/parallel.md). Say so before MPI starts
    // rather than argList::noParallel()'s generic "invalid option"
    for (int argi = 1; argi < argc; ++argi)
    {
        if (std::string(argv[argi]) == "-parallel")
        {
            FatalErrorInFunction
                << "fiberSeed does not run in parallel: seed the"
                << " undecomposed case (fiberSeed without -parallel), then"
                << " decomposePar, which carries the cloud (lagrangian/"
                << "fiberCloud with all its fields) to the processors"
                << " (docs/parallel.md)" << exit(FatalError);
        }
    }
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
        const fiberRandomSeeder seeder
        (
            mesh,
            seedDict,
            seedRegion::regionTypeNames.get(seedMethodNames[method]),
            runTime.path()
        );
        seeder.seed(fibers);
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
