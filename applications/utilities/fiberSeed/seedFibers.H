/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::seedFibers

Description
    The straight fibers that fiberSeed generates (methods box, cylinder,
    cellZone), as the packings see them: per fiber the axis length L, the
    radius a and the number of segments, in placing order (largest volume
    first, which is also the fiberId), and the centre and unit direction
    that the packing gives it. The packings (fiberRsaSeeder,
    fiberGrowSeeder) only set centre and dir; L, a and nSeg are drawn
    once (fiberRandomSeeder) and never changed, so that the placed
    lengths follow the distribution.

Usage
    seedFibers fibers(n);
    fibers.L[f] = ...; fibers.a[f] = ...; fibers.nSeg[f] = ...;
    scalar phi = fibers.volume(fibers.size())/region.volume();

\*---------------------------------------------------------------------------*/

#ifndef seedFibers_H
#define seedFibers_H

#include "scalarList.H"
#include "labelList.H"
#include "pointField.H"
#include "mathematicalConstants.H"

namespace Foam
{

struct seedFibers
{
    //- Axis length [m]
    scalarList L;

    //- Radius [m]
    scalarList a;

    //- Segments
    labelList nSeg;

    //- Centre and unit direction: set by the packing
    List<point> centre;
    List<vector> dir;


    //- n fibers, all zero
    explicit seedFibers(const label n)
    :
        L(n, Zero),
        a(n, Zero),
        nSeg(n, Zero),
        centre(n, Zero),
        dir(n, Zero)
    {}

    label size() const
    {
        return L.size();
    }

    //- Capsule volume of a straight fiber of length L, diameter d: the
    //  volume the targets and fractions count (docs/fiberSeed.md)
    static scalar volume(const scalar L, const scalar d)
    {
        using constant::mathematical::pi;
        return pi*sqr(d)*L/4 + pi*pow3(d)/6;
    }

    //- Volume of the fibers [0, n) with their radii scaled by s (grow:
    //  the volume fraction on the way to full size)
    scalar volume(const label n, const scalar s = 1) const
    {
        scalar v = 0;
        for (label f = 0; f < n; ++f)
        {
            v += volume(L[f], 2*s*a[f]);
        }
        return v;
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
