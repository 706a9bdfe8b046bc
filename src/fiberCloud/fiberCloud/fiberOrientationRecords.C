/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberOrientationRecords.H"
#include "OSspecific.H"
#include "state/FiberSet.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberOrientationRecords::fiberOrientationRecords
(
    const Time& runTime,
    const word& cloudName,
    const label interval
)
:
    runTime_(runTime),
    cloudName_(cloudName),
    interval_(interval)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberOrientationRecords::write
(
    const fiberCore::FiberSet& all,
    const scalar t
)
{
    if (!Pstream::master())
    {
        return;
    }
    if (!file_)
    {
        const fileName dir
        (
            runTime_.globalPath()/"postProcessing"/cloudName_
           /runTime_.timeName(runTime_.startTime().value())
        );
        mkDir(dir);
        file_.reset(new OFstream(dir/"orientations.dat"));
        file_()
            << "# time fiberId nSegments ex ey ez p0x p0y p0z maxHingeAngle"
            << " cx cy cz" << nl
            << "# e: unit end-to-end vector (last hinge - first hinge),"
            << " p0: direction of segment 0, angle [rad], c: centre of"
            << " mass [m] (of the unwrapped chain, from segment 0's"
            << " particle)" << nl;
        file_().precision(12);
    }
    OFstream& os = file_();
    for (int f = 0; f < all.nFibers(); ++f)
    {
        const int N = all.nSegments(f);
        const int h0 = all.hingeBegin(f);
        const fiberCore::Vector3 e = (all.x[h0 + N] - all.x[h0]).normalized();
        const fiberCore::Vector3& p0 = all.p[all.segBegin(f)];
        scalar a = 0;
        for (int h = 1; h < N; ++h)
        {
            a = max(a, all.hingeAngle(f, h));
        }
        fiberCore::Vector3 c = fiberCore::Vector3::Zero();
        for (int i = 0; i < N; ++i)
        {
            const int k = all.segBegin(f) + i;
            c += all.l[k]*(all.x[h0 + i] + 0.5*all.l[k]*all.p[k]);
        }
        c /= all.contourLength(f);
        os  << t << ' ' << all.id[f] << ' ' << N << ' '
            << e.x() << ' ' << e.y() << ' ' << e.z() << ' '
            << p0.x() << ' ' << p0.y() << ' ' << p0.z() << ' ' << a << ' '
            << c.x() << ' ' << c.y() << ' ' << c.z() << nl;
    }
    os.flush();
}


// ************************************************************************* //
