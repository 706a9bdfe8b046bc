/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberRandomSeeder.H"
#include "fiberRsaSeeder.H"
#include "fiberGrowSeeder.H"
#include "readChoice.H"
#include "MinMax.H"
#include "tensor.H"

#include <algorithm>
#include <cmath>
#include <numeric>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::fiberRandomSeeder::packingType>
Foam::fiberRandomSeeder::packingTypeNames
({
    { packingType::rsa, "rsa" },
    { packingType::lattice, "lattice" },
    { packingType::relax, "relax" },
    { packingType::grow, "grow" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberRandomSeeder::fiberRandomSeeder
(
    const fvMesh& mesh,
    const dictionary& dict,
    const seedRegion::regionType type,
    const fileName& casePath
)
:
    wallStart_(std::chrono::steady_clock::now()),
    dict_(dict),
    region_(mesh, dict, type),
    lengthDist_(dict, "length", casePath),
    diameterDist_(dict, "diameter", casePath),
    orientation_(dict, casePath),
    byCount_(false),
    bySegmentLength_(false),
    segmentLength_(0),
    nSegments_(0),
    seed_(1),
    maxAttempts_(0),
    packing_(packingType::rsa),
    relaxSweeps_(0),
    growSet_()
{
    readSettings();
    describe();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberRandomSeeder::readSettings()
{
    byCount_ = dict_.found("count");
    if (byCount_ == dict_.found("volumeFraction"))
    {
        FatalIOErrorInFunction(dict_)
            << "Give exactly one of the keywords count and volumeFraction"
            << nl << exit(FatalIOError);
    }
    bySegmentLength_ = dict_.found("segmentLength");
    if (bySegmentLength_ == dict_.found("nSegments"))
    {
        FatalIOErrorInFunction(dict_)
            << "Give exactly one of the keywords segmentLength and nSegments"
            << nl << exit(FatalIOError);
    }
    if (bySegmentLength_)
    {
        segmentLength_ =
            dict_.getCheck<scalar>("segmentLength", scalarMinMax::ge(VSMALL));
    }
    else
    {
        nSegments_ = dict_.getCheck<label>("nSegments", labelMinMax::ge(1));
    }

    seed_ = dict_.getOrDefault<label>("seed", 1);
    maxAttempts_ = dict_.getCheckOrDefault<label>
    (
        "maxAttempts", 100000, labelMinMax::ge(1)
    );
    packing_ = readChoice(packingTypeNames, dict_, "packing", packingType::rsa);
    if
    (
        packing_ == packingType::lattice
     && orientation_.type() == seedOrientation::orientationType::random3D
    )
    {
        FatalIOErrorInFunction(dict_)
            << "packing lattice needs an orientation of type aligned,"
            << " randomPlanar or histogram, not random3D" << nl
            << exit(FatalIOError);
    }
    if (packing_ == packingType::grow)
    {
        growSet_ =
            fiberGrowSeeder::readSettings(dict_.subOrEmptyDict("growCoeffs"));
    }
    if (packing_ == packingType::relax)
    {
        relaxSweeps_ =
            dict_.subOrEmptyDict("relaxCoeffs").getCheckOrDefault<label>
            (
                "maxSweeps", 2000, labelMinMax::ge(1)
            );
    }
}


void Foam::fiberRandomSeeder::describe() const
{
    Info<< region_.describe().c_str() << nl
        << lengthDist_.describe().c_str() << nl
        << diameterDist_.describe().c_str() << nl
        << orientation_.describe().c_str() << nl
        << "seed " << seed_ << ", maxAttempts " << maxAttempts_
        << ", packing " << packingTypeNames[packing_];
    if (packing_ == packingType::relax)
    {
        Info<< " (maxSweeps " << relaxSweeps_ << ")";
    }
    if (packing_ == packingType::grow)
    {
        Info<< " (maxSweeps " << growSet_.maxSweeps << ", startScale "
            << growSet_.s0 << ", maxGrowth " << growSet_.gMax << ")";
    }
    Info<< nl;
}


Foam::scalar Foam::fiberRandomSeeder::draw
(
    seedRandom& rng,
    DynamicList<scalar>& L,
    DynamicList<scalar>& d
) const
{
    // Length first, then diameter: the order of the stream
    const auto drawOne = [&]()
    {
        L.append(lengthDist_.sample(rng));
        d.append(diameterDist_.sample(rng));
        return seedFibers::volume(L.last(), d.last());
    };

    if (byCount_)
    {
        const label count = dict_.getCheck<label>("count", labelMinMax::ge(1));
        scalar vTarget = 0;
        for (label i = 0; i < count; ++i)
        {
            vTarget += drawOne();
        }
        return vTarget;
    }

    const scalar phi =
        dict_.getCheck<scalar>("volumeFraction", scalarMinMax(VSMALL, 1));
    // Far more fibers than any packing holds is a wrong unit
    const label maxFibers = 50000000;
    scalar v = 0;
    while (v < phi*region_.volume())
    {
        v += drawOne();
        if (L.size() > maxFibers)
        {
            FatalIOErrorInFunction(dict_)
                << "volumeFraction " << phi << " of a region of "
                << region_.volume() << " m^3 needs over " << maxFibers
                << " fibers: check the units of length and diameter"
                << nl << exit(FatalIOError);
        }
    }
    return phi*region_.volume();
}


Foam::seedFibers Foam::fiberRandomSeeder::largestFirst
(
    const DynamicList<scalar>& L,
    const DynamicList<scalar>& d
) const
{
    const label n = L.size();

    // Stable: ties keep the order drawn
    labelList order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](const label i, const label j)
        {
            return
                seedFibers::volume(L[i], d[i])
              > seedFibers::volume(L[j], d[j]);
        }
    );

    seedFibers fibers(n);
    forAll(order, f)
    {
        fibers.L[f] = L[order[f]];
        fibers.a[f] = 0.5*d[order[f]];
        fibers.nSeg[f] =
            bySegmentLength_
          ? max(label(1), label(std::round(fibers.L[f]/segmentLength_)))
          : nSegments_;
    }
    return fibers;
}


long Foam::fiberRandomSeeder::place
(
    seedFibers& fibers,
    seedRandom& rng,
    const scalar vTarget,
    long& nSweeps
) const
{
    if (packing_ == packingType::grow)
    {
        fiberGrowSeeder grow
        (
            region_, orientation_, fibers, maxAttempts_, growSet_
        );
        grow.place(rng);
        nSweeps = grow.nSweeps();
        return grow.nAttempts();
    }

    using rsaType = fiberRsaSeeder::packingType;
    fiberRsaSeeder::settings set;
    set.packing =
        (packing_ == packingType::lattice) ? rsaType::lattice
      : (packing_ == packingType::relax) ? rsaType::relax
      : rsaType::rsa;
    set.maxAttempts = maxAttempts_;
    set.maxSweeps = relaxSweeps_;
    set.vTarget = vTarget;
    fiberRsaSeeder rsa(region_, orientation_, fibers, set);
    rsa.place(rng);
    nSweeps = rsa.nSweeps();
    return rsa.nAttempts();
}


Foam::symmTensor Foam::fiberRandomSeeder::addToCloud
(
    const seedFibers& fibers,
    fiberCloud& cloud
) const
{
    symmTensor A(Zero);
    for (label f = 0; f < fibers.size(); ++f)
    {
        const scalar L = fibers.L[f];
        const vector& p = fibers.dir[f];
        const scalar l = L/fibers.nSeg[f];
        for (label k = 0; k < fibers.nSeg[f]; ++k)
        {
            // (periodic box: each centre wrapped into the box; the cloud
            // rebuilds the chain from segment 0, fiberChainMap)
            const point c
            (
                region_.wrap(fibers.centre[f] + ((k + 0.5)*l - 0.5*L)*p)
            );
            if (!cloud.addSegment(c, f, k, p, l, 2*fibers.a[f]))
            {
                FatalErrorInFunction
                    << "Segment " << k << " of fiber " << f << " at " << c
                    << " passed the mesh test but is outside the mesh"
                    << abort(FatalError);
            }
        }
        A += sqr(p);
    }
    A /= fibers.size();
    return A;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberRandomSeeder::seed(fiberCloud& cloud) const
{
    seedRandom rng(static_cast<std::uint64_t>(seed_));

    // 1. Draw the fibers
    DynamicList<scalar> Ldraw;
    DynamicList<scalar> ddraw;
    const scalar vTarget = draw(rng, Ldraw, ddraw);
    seedFibers fibers(largestFirst(Ldraw, ddraw));
    const label n = fibers.size();
    const scalar V = region_.volume();
    Info<< "Drew " << n << " fibers: volume fraction "
        << fibers.volume(n)/V << ", mean length " << sum(fibers.L)/n << " m"
        << nl << endl;

    // 2. Place them
    long nSweeps = 0;
    const long nAttempts = place(fibers, rng, vTarget, nSweeps);

    // 3. The cloud
    const symmTensor A(addToCloud(fibers, cloud));

    const scalar seconds = std::chrono::duration<scalar>
    (
        std::chrono::steady_clock::now() - wallStart_
    ).count();
    Info<< nl << "Placed " << n << " fibers, volume fraction "
        << fibers.volume(n)/V << " (target " << vTarget/V << "), attempts "
        << nAttempts;
    if (packing_ == packingType::relax)
    {
        Info<< ", relaxation sweeps " << nSweeps;
    }
    if (packing_ == packingType::grow)
    {
        Info<< ", growth sweeps " << nSweeps;
    }
    Info<< ", seeding time " << seconds << " s" << nl
        << "Orientation tensor <pp> eigenvalues " << eigenValues(A) << nl;
}


// ************************************************************************* //
