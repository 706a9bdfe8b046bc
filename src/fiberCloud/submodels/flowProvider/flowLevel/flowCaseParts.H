/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::flowCaseParts

Description
    Which part of a separate flow case (frozen, timeSeries) a processor of
    a parallel run reads, and the checks that make it sound
    (docs/parallel.md "Stage 2'"):
      - decomposed path: the flow case has processorN directories (or the
        provider's keyword decomposed is true): each processor reads its
        own processorN part. Checked at start-up (checkParts, before any
        mesh is read): the same number of processors as the fiber case,
        and per processor the same point, cell, face and internal face
        counts (the note of the part's polyMesh/owner); after the read
        (checkSameCells) the same cell centres (the flowSampler's
        same-mesh test), so the sampler uses each segment's own cell, as
        in serial on the same mesh. A fiber on more than one processor
        cannot be sampled by its owner from a local part: it stops the run
        at start-up (checkNoFiberAcross) and during the run (a sample
        outside the processor's part: fiberParallel::stepFiber).
        timeSeries reads its time levels when the fibers reach them, on the
        processors whose fibers sample; a decomposed level's read exchanges
        processor-boundary values, so every processor would have to read
        it at once: not built, the run stops at start-up.
      - whole path: the undecomposed flow case, read whole by every
        processor; when its mesh is the fiber case's undecomposed mesh the
        fiber case's cellProcAddressing maps each local cell to its flow
        cell (cellMap: no search), else the octree search.
    Every check stops with a FatalIOError on the provider's coefficients
    naming the processor and the keyword case; a serial run reads the case
    whole (no check).

SourceFiles
    flowCaseParts.C

\*---------------------------------------------------------------------------*/

#ifndef flowCaseParts_H
#define flowCaseParts_H

#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace flowCaseParts
{

//- The flow case dir is read as its decomposed parts in this run (a
//  parallel run; keyword decomposed of coeffs, default: dir has a
//  processor0 directory)
bool decomposed(const dictionary& coeffs, const fileName& dir);

//- The part of dir this processor reads: processorN (decomposed) or
//  empty (the whole case)
word part(const dictionary& coeffs, const fileName& dir);

//- The number of processorN directories of dir, counted from processor0
label nParts(const fileName& dir);

//- Start-up (every processor, before the provider reads a mesh): stop
//  unless dir has one part per processor and this processor's part has
//  the fiber mesh's point, cell, face and internal face counts
void checkParts
(
    const dictionary& coeffs,
    const fileName& dir,
    const fvMesh& fiberMesh
);

//- After the read (every processor): stop unless the part has the fiber
//  mesh's cells on every processor (same: the sampler's same-mesh test)
void checkSameCells
(
    const dictionary& coeffs,
    const fileName& dir,
    const bool same,
    const fvMesh& flowMesh,
    const fvMesh& fiberMesh
);

//- Start-up (every processor): stop if a fiber of the fiber case's
//  clouds has segments on more than one processor
void checkNoFiberAcross
(
    const dictionary& coeffs,
    const fileName& dir,
    const fvMesh& fiberMesh
);

//- Whole path in a parallel run: the flow cell of each cell of the fiber
//  mesh by its cellProcAddressing, when the flow mesh is the fiber case's
//  undecomposed mesh (every mapped cell centre within tol of the local
//  one); empty otherwise (no file, another mesh, a serial run)
labelList cellMap
(
    const fvMesh& fiberMesh,
    const fvMesh& flowMesh,
    const scalar tol
);

} // End namespace flowCaseParts
} // End namespace Foam

#endif

// ************************************************************************* //
