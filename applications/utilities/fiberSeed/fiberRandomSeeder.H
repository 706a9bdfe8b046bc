/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberRandomSeeder

Description
    fiberSeed's generated fibers (methods box, cylinder, cellZone; the
    manual is the header of fiberSeed.C and docs/fiberSeed.md):
      1. reads the dictionary: the region (seedRegion), the length and
         diameter distributions (seedDistribution), the orientation
         (seedOrientation), the target (count or volumeFraction), the
         segments (segmentLength or nSegments) and the packing;
      2. draws all fibers first, length then diameter, until there are
         count of them or their volume reaches volumeFraction times the
         region volume, and orders them largest volume first (stable:
         ties keep the order drawn), which is also their fiberId;
      3. has them placed: fiberRsaSeeder (packing rsa, lattice, relax) or
         fiberGrowSeeder (grow);
      4. adds their segments to the cloud and logs what was reached.
    One random stream (seedRandom from seed) is drawn in this order, so
    the same seed and dictionary give the same cloud, bit for bit.

Usage
    fiberRandomSeeder seeder(mesh, dict, seedRegion::regionType::box, path);
    seeder.seed(cloud);

\*---------------------------------------------------------------------------*/

#ifndef fiberRandomSeeder_H
#define fiberRandomSeeder_H

#include "fiberCloud.H"
#include "seedRegion.H"
#include "seedDistribution.H"
#include "seedOrientation.H"
#include "seedFibers.H"
#include "fiberGrowPacker.H"

#include <chrono>

namespace Foam
{

class fiberRandomSeeder
{
public:

    enum class packingType { rsa, lattice, relax, grow };

    static const Enum<packingType> packingTypeNames;

private:

    //- The seeding time is measured from construction
    const std::chrono::steady_clock::time_point wallStart_;

    const dictionary& dict_;

    const seedRegion region_;
    const seedDistribution lengthDist_;
    const seedDistribution diameterDist_;
    const seedOrientation orientation_;

    //- Target: count, else volumeFraction
    bool byCount_;

    //- Segments: of about segmentLength_, else nSegments_ per fiber
    bool bySegmentLength_;
    scalar segmentLength_;
    label nSegments_;

    label seed_;
    label maxAttempts_;
    packingType packing_;

    //- relax: sweeps before stopping
    label relaxSweeps_;

    //- grow: growCoeffs
    fiberGrowPacker::settings growSet_;


    //- Read the target, segments and packing keywords
    void readSettings();

    //- Log the region, distributions, orientation and settings
    void describe() const;

    //- Draw lengths and diameters until the target; returns the target
    //  volume
    scalar draw
    (
        seedRandom& rng,
        DynamicList<scalar>& L,
        DynamicList<scalar>& d
    ) const;

    //- The drawn fibers, largest volume first, with their segments
    seedFibers largestFirst
    (
        const DynamicList<scalar>& L,
        const DynamicList<scalar>& d
    ) const;

    //- Place the fibers with the packing (vTarget: for the messages);
    //  returns the trials in all and sets the sweeps (relax, grow)
    long place
    (
        seedFibers& fibers,
        seedRandom& rng,
        const scalar vTarget,
        long& nSweeps
    ) const;

    //- Their segments into the cloud; returns the orientation tensor
    //  <pp> of the fibers
    symmTensor addToCloud(const seedFibers& fibers, fiberCloud& cloud) const;


public:

    //- Read dict (the fiberSeedDict) for the region of the given type
    fiberRandomSeeder
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const seedRegion::regionType type,
        const fileName& casePath
    );

    //- Draw, place and add the fibers to the cloud
    void seed(fiberCloud& cloud) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
