/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberGrowSeeder

Description
    fiberSeed's packing grow: places the drawn fibers (seedFibers) in a
    seedRegion with fiberGrowPacker, which knows neither the region nor
    the mesh. This class gives it what it needs and checks what it gives
    back:
      - the start: RSA (fiberPacker) of all fibers thinned to startScale
        s0 of their diameters, at full length and with containment at the
        full size. Each fiber keeps its drawn direction and only its
        centre is redrawn, for up to directionTries trials, so that the
        accepted directions are the drawn ones: redrawing the direction
        on every trial lets a dense start keep the directions that fit
        between the neighbours (aligned; docs/fiberSeed.md);
      - the walls: box and cylinder a soft penalty on the axis ends (the
        overlap of the end caps with the walls, of the same stiffness as
        the pair overlaps); cellZone none, but a move that leaves the zone
        or the mesh is cut back (the constraint);
      - the support of the orientation: rotations about any axis normal
        to the fiber (random3D), about the plane normal (randomPlanar),
        or none (aligned, histogram);
      - after the growth: every fiber inside the region and the mesh,
        else FatalError.
    FatalError, and nothing written, when the start finds no room for a
    thinned fiber or the growth jams before full size.

Usage
    fiberGrowSeeder grow(region, orientation, fibers, settings);
    grow.place(rng);    // sets fibers.centre, fibers.dir

\*---------------------------------------------------------------------------*/

#ifndef fiberGrowSeeder_H
#define fiberGrowSeeder_H

#include "seedRegion.H"
#include "seedOrientation.H"
#include "seedFibers.H"
#include "fiberPacker.H"
#include "fiberGrowPacker.H"

namespace Foam
{

class fiberGrowSeeder
{
    using Vector3 = fiberCore::Vector3;

    const seedRegion& region_;
    const seedOrientation& orientation_;
    seedFibers& fibers_;

    //- Failed start trials for one fiber before stopping
    const label maxAttempts_;

    const fiberGrowPacker::settings set_;

    //- Trials of the start in all, directions redrawn
    long nAttempts_;
    label nRedrawn_;

    //- Iterations of the relaxation
    long nSweeps_;


    //- The RSA start of the thinned fibers
    void placeThin(seedRandom& rng);

    //- The thinned fiber f at its first free position of the start
    void placeThinFiber(const label f, fiberPacker& rsa, seedRandom& rng);

    //- cellZone: whether fiber f at c, p is inside the zone and the mesh
    bool insideZone(const label f, const vector& c, const vector& p) const;

    //- fiberGrowPacker::constraint: cellZone moves cut back
    bool constrain
    (
        const int f,
        Vector3& c,
        Vector3& p,
        const Vector3& c0,
        const Vector3& p0
    ) const;

    //- fiberGrowPacker::wall of a box and of a cylinder
    double boxWall
    (
        const int f,
        const Vector3& c,
        const Vector3& p,
        const double inflate,
        Vector3& F,
        Vector3& T
    ) const;

    double cylinderWall
    (
        const int f,
        const Vector3& c,
        const Vector3& p,
        const double inflate,
        Vector3& F,
        Vector3& T
    ) const;

    //- The region's walls (cellZone: none)
    fiberGrowPacker::wall walls() const;

    //- fiberGrowPacker::support of the orientation
    Vector3 allowed(const Vector3& p, const Vector3& w) const;

    //- The volume fraction at radius scale s
    scalar fractionAt(const scalar s) const;

    //- fiberGrowPacker::logger
    void log
    (
        const fiberGrowPacker::result& r,
        const double s,
        const double g,
        const size_t nPairs
    ) const;

    //- FatalError unless the growth reached full size
    void checkDone(const fiberGrowPacker::result& r) const;

    //- The grown positions into fibers_; FatalError for a fiber outside
    //  the region or the mesh
    void takePositions(const fiberGrowPacker& packer);

    //- The packer's run with this seeder's constraint, support, walls
    //  and log
    fiberGrowPacker::result run(fiberGrowPacker& packer) const;


public:

    //- The settings of growCoeffs (defaults: fiberGrowPacker::settings)
    static fiberGrowPacker::settings readSettings(const dictionary& dict);

    //- The fibers' L, a, nSeg are set
    fiberGrowSeeder
    (
        const seedRegion& region,
        const seedOrientation& orientation,
        seedFibers& fibers,
        const label maxAttempts,
        const fiberGrowPacker::settings& set
    );

    //- Place all fibers (centre, dir)
    void place(seedRandom& rng);

    //- Trials of the start in all
    long nAttempts() const
    {
        return nAttempts_;
    }

    //- Iterations of the relaxation
    long nSweeps() const
    {
        return nSweeps_;
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
