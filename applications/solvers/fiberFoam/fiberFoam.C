/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    fiberFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for fibers (chains of rigid segments) carried by a
    given matrix flow.

    This build reads the fiber cloud of the case, runs the time loop and
    writes the cloud at write times. The fiber dynamics (flow sampling,
    chain solve, bending, contact, breakage) are not in this build yet: the
    fibers do not move, and the log says so.

Usage
    fiberFoam [-case dir]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fiberCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Fibers (chains of rigid segments) in a given flow."
    );
    // The fibers of one chain must be solved together; until the gather
    // over processors exists, a parallel run would be silently wrong
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    fiberCloud fibers(mesh);

    Info<< "fiberCloud " << fibers.name() << ": "
        << fibers.nFibers() << " fibers, "
        << returnReduce(fibers.size(), sumOp<label>()) << " segments, "
        << "total length " << fibers.totalLength() << " m" << nl
        << "Fiber dynamics are not part of this build: the fibers are"
        << " carried through the time loop unchanged." << nl << endl;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
