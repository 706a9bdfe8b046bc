/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Function
    Foam::periodicShifts

Description
    The translations that map a point beyond a translational cyclic patch
    pair back into a mesh: +- the separation vector of each separated
    cyclic patch, and the sums of two such vectors of different
    directions (a box periodic in two or three directions). Empty when
    the mesh has no separated cyclic patches. Rotational cyclics and other
    coupled patches that are not processor patches (cyclicAMI, ...) stop
    the run with a FatalError naming the patch: they are not handled.

    The fiber chains are kept unwrapped (each fiber continuous from its
    first hinge); a segment centre or a flow sample point that lies
    outside the mesh is tried again shifted by each of these vectors.

Usage
    const List<vector> shifts(periodicShifts(mesh));

SourceFiles
    periodicShifts.C

\*---------------------------------------------------------------------------*/

#ifndef periodicShifts_H
#define periodicShifts_H

#include "polyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The periodic translations of the mesh's separated cyclic patches
List<vector> periodicShifts(const polyMesh& mesh);

} // End namespace Foam

#endif

// ************************************************************************* //
