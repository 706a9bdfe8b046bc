/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowCaseParts.H"
#include "IFstream.H"
#include "IOobject.H"
#include "labelIOList.H"
#include "HashSet.H"
#include "Map.H"
#include "Cloud.H"
#include "fiberSegment.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- The counts nPoints, nCells, nFaces, nInternalFaces of the note of a
    //  mesh's owner file (polyMesh writes them there); -1 where absent
    FixedList<label, 4> ownerCounts(const fileName& meshDir, const fvMesh& db)
    {
        FixedList<label, 4> n(-1);
        IFstream is(meshDir/"owner");
        if (!is.good())
        {
            return n;
        }
        IOobject io("owner", db.time().constant(), db);
        if (!io.readHeader(is))
        {
            return n;
        }
        const char* keys[4] = {"nPoints:", "nCells:", "nFaces:",
            "nInternalFaces:"};
        const std::string& note = io.note();
        for (label i = 0; i < 4; ++i)
        {
            const auto at = note.find(keys[i]);
            if (at != std::string::npos)
            {
                n[i] = label(std::stol(note.substr(at + strlen(keys[i]))));
            }
        }
        return n;
    }

    //- This processor's list on every processor
    template<class T>
    List<T> allGathered(const T& mine)
    {
        List<T> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = mine;
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        return all;
    }

    //- Where the keyword decomposed goes, for messages
    std::string keywordPlace(const dictionary& coeffs)
    {
        return "flowProvider/" + coeffs.dictName()
          + " of constant/fiberCloudProperties";
    }

    const char* const countNames[4] =
        {"points", "cells", "faces", "internal faces"};
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::flowCaseParts::decomposed
(
    const dictionary& coeffs,
    const fileName& dir
)
{
    return Pstream::parRun()
        && coeffs.getOrDefault<bool>("decomposed", isDir(dir/"processor0"));
}


Foam::word Foam::flowCaseParts::part
(
    const dictionary& coeffs,
    const fileName& dir
)
{
    return decomposed(coeffs, dir)
        ? word("processor" + Foam::name(Pstream::myProcNo())) : word::null;
}


Foam::label Foam::flowCaseParts::nParts(const fileName& dir)
{
    label n = 0;
    while (isDir(dir/("processor" + Foam::name(n))))
    {
        ++n;
    }
    return n;
}


void Foam::flowCaseParts::checkParts
(
    const dictionary& coeffs,
    const fileName& dir,
    const fvMesh& fiberMesh
)
{
    const label nProcs = Pstream::nProcs();
    const label n = nParts(dir);
    if (n != nProcs)
    {
        FatalIOErrorInFunction(coeffs)
            << "Parallel run on " << nProcs << " processors: the flow case "
            << dir << " (keyword case) is decomposed into " << n << " parts"
            << " (processor0 .. processor" << n - 1 << "). Each processor"
            << " reads its own part, so the flow case must be decomposed"
            << " like the fiber case (docs/parallel.md)." << nl
            << "Decompose it with the fiber case's system/decomposeParDict"
            << " (decomposePar -force -case " << dir << "), or reconstruct"
            << " it and set decomposed false in " << keywordPlace(coeffs)
            << " (every processor then reads it whole)"
            << exit(FatalIOError);
    }

    // Per processor the counts of its flow part and of its fiber mesh
    const fileName meshDir
    (
        dir/("processor" + Foam::name(Pstream::myProcNo()))/"constant"
       /polyMesh::meshSubDir
    );
    const FixedList<label, 4> flow(ownerCounts(meshDir, fiberMesh));
    const FixedList<label, 4> fiber
    ({
        fiberMesh.nPoints(), fiberMesh.nCells(), fiberMesh.nFaces(),
        fiberMesh.nInternalFaces()
    });
    const List<FixedList<label, 4>> flows(allGathered(flow));
    const List<FixedList<label, 4>> fibers(allGathered(fiber));
    label nBad = 0;
    forAll(flows, proci)
    {
        nBad += (flows[proci] != fibers[proci]);
    }
    if (!nBad)
    {
        return;
    }
    FatalIOErrorInFunction(coeffs)
        << "Parallel run: the flow case " << dir << " (keyword case) is not"
        << " decomposed like the fiber case:";
    forAll(flows, proci)
    {
        if (flows[proci] == fibers[proci])
        {
            continue;
        }
        FatalIOError << nl << "    processor" << proci << ": ";
        if (flows[proci][1] < 0)
        {
            FatalIOError
                << "no mesh counts in " << dir << "/processor" << proci
                << "/constant/polyMesh/owner (no mesh there?)";
            continue;
        }
        for (label i = 0; i < 4; ++i)
        {
            FatalIOError
                << (i ? ", " : "") << flows[proci][i] << " " << countNames[i]
                << " (fiber case " << fibers[proci][i] << ")";
        }
    }
    FatalIOError
        << nl << "Each processor reads its own part of the flow case: decompose"
        << " it with the fiber case's system/decomposeParDict (decomposePar"
        << " -force -case " << dir << "), or reconstruct it and set"
        << " decomposed false in " << keywordPlace(coeffs) << " (every processor"
        << " then reads it whole)" << exit(FatalIOError);
}


void Foam::flowCaseParts::checkSameCells
(
    const dictionary& coeffs,
    const fileName& dir,
    const bool same,
    const fvMesh& flowMesh,
    const fvMesh& fiberMesh
)
{
    const boolList all(allGathered(same));
    if (!all.found(false))
    {
        return;
    }
    FatalIOErrorInFunction(coeffs)
        << "Parallel run: the flow case " << dir << " (keyword case) is not"
        << " decomposed like the fiber case: the cells of";
    forAll(all, proci)
    {
        if (!all[proci])
        {
            FatalIOError << " processor" << proci;
        }
    }
    FatalIOError
        << " are not the fiber case's cells of that processor (the same"
        << " counts, other cell centres: another decomposition)." << nl
        << "Decompose the flow case with the fiber case's"
        << " system/decomposeParDict (decomposePar -force -case " << dir
        << "), or reconstruct it and set decomposed false in "
        << keywordPlace(coeffs) << exit(FatalIOError);
}


void Foam::flowCaseParts::checkNoFiberAcross
(
    const dictionary& coeffs,
    const fileName& dir,
    const fvMesh& fiberMesh
)
{
    labelHashSet ids;
    const HashTable<const Cloud<fiberSegment>*> clouds
    (
        fiberMesh.lookupClass<Cloud<fiberSegment>>()
    );
    forAllConstIters(clouds, iter)
    {
        for (const fiberSegment& s : *iter())
        {
            ids.insert(s.fiberId());
        }
    }
    const List<labelList> all(allGathered(ids.sortedToc()));
    Map<label> where;
    DynamicList<label> bad;
    label nBad = 0;
    forAll(all, proci)
    {
        for (const label id : all[proci])
        {
            const auto it = where.cfind(id);
            if (!it.found())
            {
                where.insert(id, proci);
            }
            else if (++nBad <= 5)
            {
                bad.append(id);
                bad.append(it.val());
                bad.append(proci);
            }
        }
    }
    if (!nBad)
    {
        return;
    }
    FatalIOErrorInFunction(coeffs)
        << "Parallel run with the decomposed flow case " << dir
        << " (keyword case): " << nBad << " fibers have segments on more"
        << " than one processor:";
    for (label i = 0; i < bad.size(); i += 3)
    {
        FatalIOError
            << nl << "    fiber " << bad[i] << " on processors " << bad[i + 1]
            << " and " << bad[i + 2];
    }
    FatalIOError
        << nl << "The owner of a fiber samples all of it, and each processor"
        << " holds only its own part of the flow case (samples are not sent"
        << " between processors: docs/parallel.md)." << nl
        << "Reconstruct the flow case (reconstructPar -case " << dir << ") and"
        << " set decomposed false in " << keywordPlace(coeffs) << " (every"
        << " processor then reads it whole), or decompose so that no fiber"
        << " is cut" << exit(FatalIOError);
}


Foam::labelList Foam::flowCaseParts::cellMap
(
    const fvMesh& fiberMesh,
    const fvMesh& flowMesh,
    const scalar tol
)
{
    if (!Pstream::parRun())
    {
        return labelList();
    }
    IOobject io
    (
        "cellProcAddressing",
        fiberMesh.facesInstance(),
        polyMesh::meshSubDir,
        fiberMesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<labelIOList>(true))
    {
        return labelList();
    }
    labelIOList addr(io);
    const vectorField& C = fiberMesh.cellCentres();
    const vectorField& flowC = flowMesh.cellCentres();
    bool ok = addr.size() == fiberMesh.nCells();
    for (label i = 0; ok && i < addr.size(); ++i)
    {
        ok = addr[i] >= 0 && addr[i] < flowMesh.nCells()
            && mag(flowC[addr[i]] - C[i]) <= tol;
    }
    labelList map;
    if (ok)
    {
        map.transfer(addr);
    }
    return map;
}


// ************************************************************************* //
