/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberCloud.H"
#include "fvMesh.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::fiberCloud::defaultName("fiberCloud");


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberCloud::fiberCloud
(
    const fvMesh& mesh,
    const word& cloudName,
    const bool readFields
)
:
    Cloud<fiberSegment>(mesh, cloudName, true),
    mesh_(mesh)
{
    if (readFields)
    {
        fiberSegment::readFields(*this);
    }
    else
    {
        // A fresh cloud: forget any positions found on disk
        clear();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fiberCloud::addSegment
(
    const point& centre,
    const label fiberId,
    const label segmentIndex,
    const vector& direction,
    const scalar length,
    const scalar diameter
)
{
    const label celli = mesh_.findCell(centre);
    if (celli < 0)
    {
        return false;
    }

    addParticle
    (
        new fiberSegment
        (
            mesh_, centre, celli, fiberId, segmentIndex,
            direction, length, diameter
        )
    );
    return true;
}


Foam::label Foam::fiberCloud::nFibers() const
{
    labelHashSet ids;
    for (const fiberSegment& p : *this)
    {
        ids.insert(p.fiberId());
    }

    // Fibers are gathered on one processor for their solve, so a fiber is
    // counted once per processor holding part of it; reduce the union
    labelList all(ids.toc());
    Pstream::combineGather(all, ListOps::uniqueEqOp<label>());
    Pstream::combineScatter(all);
    return all.size();
}


Foam::scalar Foam::fiberCloud::totalLength() const
{
    scalar sum = 0;
    for (const fiberSegment& p : *this)
    {
        sum += p.length();
    }
    return returnReduce(sum, sumOp<scalar>());
}


// ************************************************************************* //
