/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::seedRegion

Description
    The region that fiberSeed fills (method box, cylinder or cellZone) and
    the containment rules for a straight fiber (capsule of axis length L,
    radius a, centre c, direction p, ends c -+ (L/2) p):
      - box:      the whole capsule inside [min, max]: both axis ends at
                  least a from every face (exact: the box is convex)
      - cylinder: the whole capsule inside the cylinder from p1 to p2 of
                  radius: both axis ends at least a from the mantle and
                  from the end discs (exact: the cylinder is convex)
      - cellZone: both axis ends, the six points at distance a from
                  each end along +-x, +-y, +-z, and every segment centre in
                  a cell of the zone: exact for a zone that is a box aligned
                  with the axes; other zones can let the capsule surface
                  stick out by up to a (1 - 1/sqrt(3)) through a flat face,
                  or more where the axis cuts a re-entrant corner
    and, for every method, both axis ends and every segment centre inside
    a cell of the mesh (the cloud needs the centres; the ends keep the
    fiber within the mesh). The region volume is the geometric one (box,
    cylinder) or the sum of the zone's cell volumes.

    A box or cylinder that does not intersect the mesh is a FatalIOError
    at construction, before any packing (else every trial fails and the
    packing reads as saturated): it intersects when the bounding boxes
    overlap and one sample point of the region lies in a cell: a 16^3
    lattice over the overlap of the bounding boxes (the points inside the
    region), 256 points on the cylinder's axis (a cylinder thinner than
    the lattice), or a cell centre inside the region (a region thinner
    than both). A cellZone lies in the mesh by construction.

    sampleCentre() draws the centre for a given direction uniformly over
    the box (or bounding box) shrunk by a + (L/2)|p_i| per axis, i.e. over
    the centres that can contain the fiber (box: exactly those), so that
    the orientation distribution is not biased by the walls when space is
    free; the cylinder draws uniformly in the cylinder shrunk by a and
    along the axis by a + (L/2)|p.axis|.

    Periodic box (boxCoeffs/periodic, a list of axes such as (x z)): along
    a periodic axis the box must span a translational cyclic pair of the
    mesh exactly (its separation equals the box's extent along that axis,
    else a FatalIOError). Along it, a fiber may cross the box faces: the
    containment and the centre's sampling ignore that axis (centres
    uniform over the whole extent), the mesh test wraps every point into
    the box (wrap()), and the packings see the images (fiberPacker,
    fiberGrowPacker). fiberSeed writes each segment at its centre wrapped
    into the box; the cloud rebuilds the chain from its first segment, so
    the fiber is continuous (fiberChainMap).

Usage
    \verbatim
    method          box;
    boxCoeffs       { min (0 0 0); max (1e-3 1e-3 1e-3); }
    // boxCoeffs    { min (0 0 0); max (1e-3 1e-3 1e-3); periodic (x z); }

    method          cylinder;
    cylinderCoeffs  { p1 (0 0 0); p2 (0 0 1e-3); radius 5e-4; }

    method          cellZone;
    cellZoneCoeffs  { name fiberZone; }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef seedRegion_H
#define seedRegion_H

#include "fvMesh.H"
#include "Enum.H"
#include "boundBox.H"
#include "seedRandom.H"

namespace Foam
{

class seedRegion
{
public:

    enum class regionType { box, cylinder, cellZone };

    static const Enum<regionType> regionTypeNames;

private:

    const fvMesh& mesh_;

    regionType type_;

    //- Bounding box (box: the box itself)
    boundBox bb_;

    //- cylinder: start, unit axis, length, radius
    point p1_;
    vector axis_;
    scalar height_;
    scalar radius_;

    //- cellZone: its name, and per mesh cell whether it is in it
    word zoneName_;
    boolList inZone_;

    scalar volume_;

    //- box: the periodic axes (boxCoeffs/periodic)
    FixedList<bool, 3> periodic_;

    //- FatalIOError unless each periodic axis is a translational cyclic
    //  pair of the mesh of the box's extent
    void checkPeriodic(const dictionary& dict) const;

    //- A point inside a cell of the mesh (and of the zone)
    bool insideCells(const point& x) const;

    //- Whether the point x lies in the box or cylinder
    bool inShape(const point& x) const;

    //- Whether some sample point of the box or cylinder lies in a cell
    //  (class description)
    bool sampleInMesh() const;

    //- FatalIOError naming dict (the <method>Coeffs) unless the box or
    //  cylinder intersects the mesh
    void checkIntersectsMesh(const dictionary& dict) const;

public:

    //- Read <method>Coeffs of dict
    seedRegion(const fvMesh& mesh, const dictionary& dict, regionType type);

    regionType type() const
    {
        return type_;
    }

    const boundBox& bounds() const
    {
        return bb_;
    }

    scalar volume() const
    {
        return volume_;
    }

    //- The periodic axes (box only; all false otherwise)
    const FixedList<bool, 3>& periodic() const
    {
        return periodic_;
    }

    //- Any axis periodic
    bool anyPeriodic() const
    {
        return periodic_[0] || periodic_[1] || periodic_[2];
    }

    //- x mapped into [min, max) along the periodic axes
    point wrap(const point& x) const;

    //- cylinder: start, unit axis, length, radius
    const point& cylinderStart() const
    {
        return p1_;
    }
    const vector& cylinderAxis() const
    {
        return axis_;
    }
    scalar cylinderHeight() const
    {
        return height_;
    }
    scalar cylinderRadius() const
    {
        return radius_;
    }

    //- A centre for a fiber of direction p, length L, radius a (false if
    //  no centre can hold it)
    bool sampleCentre
    (
        const vector& p,
        const scalar L,
        const scalar a,
        seedRandom& rng,
        point& c
    ) const;

    //- Whether the fiber lies inside the region (cheap: box and cylinder
    //  exact, cellZone its bounding box)
    bool contains
    (
        const point& c,
        const vector& p,
        const scalar L,
        const scalar a
    ) const;

    //- Whether its axis ends and its nSeg segment centres lie in cells of
    //  the mesh (cellZone: of the zone, also the points a from the ends
    //  along the axes): octree searches, call last
    bool insideMesh
    (
        const point& c,
        const vector& p,
        const scalar L,
        const scalar a,
        const label nSeg
    ) const;

    //- A one-line description for the log
    string describe() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
