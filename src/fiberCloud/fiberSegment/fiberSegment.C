/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberSegment.H"
#include <limits>
#include "Cloud.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(fiberSegment, 0);
    defineTemplateTypeNameAndDebug(Cloud<fiberSegment>, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberSegment::fiberSegment
(
    const polyMesh& mesh,
    const vector& centre,
    const label celli,
    const label fiberId,
    const label segmentIndex,
    const vector& direction,
    const scalar length,
    const scalar diameter
)
:
    particle(mesh, centre, celli),
    fiberId_(fiberId),
    segmentIndex_(segmentIndex),
    status_(0),
    hasHistory_(0),
    family_(-1),
    familyIndex_(segmentIndex),
    direction_(direction),
    v_(Zero),
    w_(Zero),
    vHist_(Zero),
    wHist_(Zero),
    length_(length),
    diameter_(diameter),
    hingeAngle_(0),
    hinge_(vector::uniform(std::numeric_limits<scalar>::quiet_NaN()))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberSegment::transformProperties(const tensor& T)
{
    particle::transformProperties(T);
    direction_ = transform(T, direction_);
    v_ = transform(T, v_);
    w_ = transform(T, w_);
    vHist_ = transform(T, vHist_);
    wHist_ = transform(T, wHist_);
}


void Foam::fiberSegment::transformProperties(const vector& separation)
{
    particle::transformProperties(separation);
}


// ************************************************************************* //
