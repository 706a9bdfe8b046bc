/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberRsaSeeder

Description
    fiberSeed's packings rsa, lattice and relax: places the drawn fibers
    (seedFibers, largest volume first) in a seedRegion by random sequential
    addition, the overlap test by fiberPacker (O(1) per trial).
      - rsa: per trial a direction (seedOrientation), then a centre uniform
        among those that can hold the fiber (seedRegion::sampleCentre),
        then the tests, the cheapest first: inside the region, no overlap
        with a placed fiber, axis ends and segment centres inside the
        mesh. A fiber is placed at its first trial that passes; after
        maxAttempts failed trials the packing is saturated: FatalError
        stating the fibers placed and the volume fraction reached.
      - lattice (aligned, randomPlanar, histogram): the centre is snapped
        to a hexagonal lattice of lines of spacing d_max (1 + 1e-9)
        parallel to the direction (aligned), or to planes that far apart
        normal to the plane normal (planar), through a point d_max/2
        inside the lower corner of the region's bounding box; then rsa.
      - relax: rsa until a fiber fails maxAttempts trials; that one and
        the rest go in overlapping (inside region and mesh, the least
        overlap energy of 20 random positions each); then sweeps over the
        overlapping fibers move each by 0.55 of its overlap push (and
        rotate it by its overlap torque, within the orientation's
        support) plus noise, or else randomly, keeping a move when the
        fiber's overlap energy falls, seen with radii inflated by 2 %;
        until no overlap is left (FatalError after maxSweeps sweeps).
    The random stream is drawn in a fixed order (fiber by fiber, trial by
    trial, then sweep by sweep): the same stream gives the same packing.

Usage
    fiberRsaSeeder rsa(region, orientation, fibers, settings);
    rsa.place(rng);     // sets fibers.centre, fibers.dir

\*---------------------------------------------------------------------------*/

#ifndef fiberRsaSeeder_H
#define fiberRsaSeeder_H

#include "seedRegion.H"
#include "seedOrientation.H"
#include "seedFibers.H"
#include "fiberPacker.H"

namespace Foam
{

class fiberRsaSeeder
{
public:

    enum class packingType { rsa, lattice, relax };

    struct settings
    {
        packingType packing = packingType::rsa;
        //- Failed trials for one fiber before it is saturated
        label maxAttempts = 100000;
        //- relax: sweeps before stopping
        label maxSweeps = 2000;
        //- The target volume (for the messages)
        scalar vTarget = 0;
    };

private:

    const seedRegion& region_;
    const seedOrientation& orientation_;
    seedFibers& fibers_;
    const settings set_;

    //- The overlap test of the placed fibers
    fiberPacker packer_;

    //- lattice: spacing, origin, and (e1, e2, axis) a frame of the
    //  orientation's axis
    scalar spacing_;
    point latticeOrigin_;
    vector e1_;
    vector e2_;

    //- Trials in all
    long nAttempts_;

    //- The fibers placed without overlap (relax: the rest went in
    //  overlapping)
    label nRsa_;

    //- relax: sweeps, and the state after the last count
    label nSweeps_;
    scalar energy_;
    label nOverlapping_;


    //- The nearest lattice centre to c
    point snap(const point& c) const;

    //- Whether fiber f at c, p passes the tests (the cheapest first)
    bool accepted(const label f, const point& c, const vector& p) const;

    //- The volume fraction of the first nPlaced fibers
    scalar volumeFraction(const label nPlaced) const;

    //- RSA trials for fiber f until it fits (true); relax: false when it
    //  finds no room (nRsa_ is then f); else FatalError
    bool placeFree(const label f, seedRandom& rng);

    //- Fiber f in at the least overlap of a few positions (relax)
    void placeOverlapping(const label f, seedRandom& rng);

    //- Set energy_ and nOverlapping_ of the current positions
    void countOverlaps();

    //- One relaxation move of fiber f (when it overlaps)
    void relaxFiber(const label f, seedRandom& rng);

    //- Sweeps until no overlap is left (relax)
    void relax(seedRandom& rng);


public:

    //- The fibers' L, a, nSeg are set; the overlap grid covers the region
    fiberRsaSeeder
    (
        const seedRegion& region,
        const seedOrientation& orientation,
        seedFibers& fibers,
        const settings& set
    );

    //- Place all fibers (centre, dir)
    void place(seedRandom& rng);

    //- Trials in all
    long nAttempts() const
    {
        return nAttempts_;
    }

    //- relax: sweeps
    label nSweeps() const
    {
        return nSweeps_;
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
