/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    fiberSeed

Group
    grpPreProcessingUtilities

Description
    Puts fibers into a case: writes the fiber cloud at the start time.

    Fibers come from a CSV file of hinge coordinates, one row per hinge, in
    order along each fiber (a fiber of N segments has N+1 rows):
    \verbatim
        fiberId,x,y,z
        0,0.001,0.002,0.0005
        0,0.0012,0.002,0.0005
        ...
    \endverbatim
    A header line is optional, '#' starts a comment. Rows of one fiber must
    be consecutive. Each segment becomes one particle at its centre. The
    cloud is written with the case's writeFormat (ascii or binary): v1912's
    barycentric "coordinates" cannot be written by hand.

Usage
    fiberSeed [-case dir] [-dict file]

    system/fiberSeedDict:
    \verbatim
    cloud       fiberCloud;     // optional, default fiberCloud
    method      csv;
    csvCoeffs
    {
        file        "<constant>/fibers.csv";
        diameter    1e-5;       // [m]
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fiberCloud.H"
#include "IFstream.H"
#include "stringOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

struct hingeRow
{
    Foam::label fiberId;
    Foam::point x;
    Foam::label lineNo;
};


// Read all rows of a CSV of fiberId,x,y,z
Foam::DynamicList<hingeRow> readHingeCsv(const Foam::fileName& file)
{
    using namespace Foam;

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

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write the fiber cloud at the start time from a CSV of hinges."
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
    const word method(seedDict.get<word>("method"));
    if (method != "csv")
    {
        FatalIOErrorInFunction(seedDict)
            << "Unknown method " << method << " for keyword 'method'."
            << " Valid methods: (csv)" << nl
            << exit(FatalIOError);
    }
    const dictionary& coeffs = seedDict.subDict("csvCoeffs");
    fileName csvFile(coeffs.get<fileName>("file"));
    csvFile.expand();
    if (!csvFile.isAbsolute())
    {
        csvFile = runTime.path()/csvFile;
    }
    const scalar d = coeffs.getCheck<scalar>("diameter", scalarMinMax::ge(SMALL));

    const DynamicList<hingeRow> rows(readHingeCsv(csvFile));

    fiberCloud fibers(mesh, cloudName, false);

    labelHashSet seen;
    label nFibers = 0;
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
        ++nFibers;
        start = end;
    }

    Info<< "Seeded " << nFibers << " fibers, " << fibers.size()
        << " segments, total length " << fibers.totalLength() << " m"
        << " into cloud " << cloudName << " at time " << runTime.timeName()
        << nl << endl;

    fibers.write();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
