/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberGrowSeeder.H"
#include "coreVectors.H"
#include "MinMax.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberGrowSeeder::fiberGrowSeeder
(
    const seedRegion& region,
    const seedOrientation& orientation,
    seedFibers& fibers,
    const label maxAttempts,
    const fiberGrowPacker::settings& set
)
:
    region_(region),
    orientation_(orientation),
    fibers_(fibers),
    maxAttempts_(maxAttempts),
    set_(set),
    nAttempts_(0),
    nRedrawn_(0),
    nSweeps_(0)
{}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

fiberGrowPacker::settings Foam::fiberGrowSeeder::readSettings
(
    const dictionary& dict
)
{
    fiberGrowPacker::settings set;
    set.maxSweeps = dict.getCheckOrDefault<label>
    (
        "maxSweeps", 200000, labelMinMax::ge(1)
    );
    set.s0 = dict.getCheckOrDefault<scalar>
    (
        "startScale", set.s0, scalarMinMax(1e-3, 1)
    );
    set.gMax = dict.getCheckOrDefault<scalar>
    (
        "maxGrowth", set.gMax, scalarMinMax(1e-4, 0.5)
    );
    set.g0 = min(set.g0, set.gMax);
    set.growTol = dict.getCheckOrDefault<scalar>
    (
        "growTolerance", set.growTol, scalarMinMax(1e-3, 0.5)
    );
    set.logEvery = dict.getCheckOrDefault<label>
    (
        "logEvery", 1000, labelMinMax::ge(0)
    );
    set.directionTries = dict.getCheckOrDefault<label>
    (
        "directionTries", set.directionTries, labelMinMax::ge(1)
    );
    return set;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberGrowSeeder::placeThin(seedRandom& rng)
{
    // The grid of the overlap test of the start (that of rsa)
    fiberPacker rsa(region_.bounds(), fibers_.L, fibers_.a, region_.periodic());
    Info<< "Overlap grid " << rsa.nCells() << " cells" << nl;
    for (label f = 0; f < fibers_.size(); ++f)
    {
        placeThinFiber(f, rsa, rng);
    }
}


void Foam::fiberGrowSeeder::placeThinFiber
(
    const label f,
    fiberPacker& rsa,
    seedRandom& rng
)
{
    // The direction is kept for directionTries centre trials (class
    // description: a dense start must not select the directions)
    const scalar L = fibers_.L[f];
    const scalar a = fibers_.a[f];
    vector p(orientation_.sample(rng));
    for (label tries = 1; ; ++tries)
    {
        ++nAttempts_;
        if (tries % set_.directionTries == 0)
        {
            p = orientation_.sample(rng);
            ++nRedrawn_;
        }
        point c;
        if
        (
            region_.sampleCentre(p, L, a, rng, c)
         && region_.contains(c, p, L, a)
         && rsa.fits(f, c, p, set_.s0)
         && region_.insideMesh(c, p, L, a, fibers_.nSeg[f])
        )
        {
            fibers_.centre[f] = c;
            fibers_.dir[f] = p;
            rsa.insert(f, c, p);
            return;
        }
        if (tries >= maxAttempts_)
        {
            FatalErrorInFunction
                << "packing grow: no room for fiber " << f << " (L " << L
                << ", d " << 2*a << ") thinned to growCoeffs/startScale "
                << set_.s0 << " after maxAttempts " << maxAttempts_
                << " trials (RSA start): lower startScale" << nl
                << "Nothing was written." << exit(FatalError);
        }
    }
}


bool Foam::fiberGrowSeeder::insideZone
(
    const label f,
    const vector& c,
    const vector& p
) const
{
    const scalar L = fibers_.L[f];
    const scalar a = fibers_.a[f];
    return
        region_.contains(c, p, L, a)
     && region_.insideMesh(c, p, L, a, fibers_.nSeg[f]);
}


bool Foam::fiberGrowSeeder::constrain
(
    const int f,
    Vector3& c,
    Vector3& p,
    const Vector3& c0,
    const Vector3& p0
) const
{
    // Box and cylinder have their walls; a cellZone has no analytic
    // surface to push from, so a move that leaves it is cut back: the
    // turn, else the shift, else both
    if
    (
        region_.type() != seedRegion::regionType::cellZone
     || insideZone(f, toFoam(c), toFoam(p))
    )
    {
        return false;
    }
    if (insideZone(f, toFoam(c), toFoam(p0)))
    {
        p = p0;
        return true;
    }
    if (insideZone(f, toFoam(c0), toFoam(p)))
    {
        c = c0;
        return true;
    }
    c = c0;
    p = p0;
    return true;
}


double Foam::fiberGrowSeeder::boxWall
(
    const int f,
    const Vector3& c,
    const Vector3& p,
    const double inflate,
    Vector3& F,
    Vector3& T
) const
{
    const point& lo = region_.bounds().min();
    const point& hi = region_.bounds().max();
    const double L = fibers_.L[f];
    const double r = inflate*fibers_.a[f];
    double worst = 0;
    for (const double side : {-0.5, 0.5})
    {
        const Vector3 x(c + side*L*p);
        Vector3 push(Vector3::Zero());
        for (direction i = 0; i < 3; ++i)
        {
            if (region_.periodic()[i])
            {
                continue;
            }
            push[i] =
                std::max(0.0, lo[i] + r - x[i])
              - std::max(0.0, x[i] - (hi[i] - r));
            worst = std::max(worst, std::abs(push[i])/r);
        }
        F += push;
        T += (x - c).cross(push);
    }
    return worst;
}


double Foam::fiberGrowSeeder::cylinderWall
(
    const int f,
    const Vector3& c,
    const Vector3& p,
    const double inflate,
    Vector3& F,
    Vector3& T
) const
{
    const Vector3 axis(toEigen(region_.cylinderAxis()));
    const Vector3 p1(toEigen(region_.cylinderStart()));
    const double H = region_.cylinderHeight();
    const double R = region_.cylinderRadius();
    const double L = fibers_.L[f];
    const double r = inflate*fibers_.a[f];
    double worst = 0;
    for (const double side : {-0.5, 0.5})
    {
        const Vector3 x(c + side*L*p);
        const double h = (x - p1).dot(axis);
        const Vector3 radial(x - p1 - h*axis);
        const double rho = radial.norm();
        const double hPush =
            std::max(0.0, r - h) - std::max(0.0, h - (H - r));
        const double rPush = std::max(0.0, rho - (R - r));
        Vector3 push(hPush*axis);
        if (rPush > 0)
        {
            push -= (rPush/rho)*radial;
        }
        worst = std::max(worst, std::max(std::abs(hPush), rPush)/r);
        F += push;
        T += (x - c).cross(push);
    }
    return worst;
}


fiberGrowPacker::wall Foam::fiberGrowSeeder::walls() const
{
    switch (region_.type())
    {
        case seedRegion::regionType::box:
            return [this]
            (
                const int f, const Vector3& c, const Vector3& p,
                const double inflate, Vector3& F, Vector3& T
            )
            {
                return boxWall(f, c, p, inflate, F, T);
            };
        case seedRegion::regionType::cylinder:
            return [this]
            (
                const int f, const Vector3& c, const Vector3& p,
                const double inflate, Vector3& F, Vector3& T
            )
            {
                return cylinderWall(f, c, p, inflate, F, T);
            };
        default:
            // cellZone: the constraint instead
            return fiberGrowPacker::wall();
    }
}


Foam::fiberGrowSeeder::Vector3 Foam::fiberGrowSeeder::allowed
(
    const Vector3& p,
    const Vector3& w
) const
{
    using oType = seedOrientation::orientationType;
    switch (orientation_.type())
    {
        case oType::random3D:
            return Vector3(w - w.dot(p)*p);
        case oType::randomPlanar:
        {
            const Vector3 axis(toEigen(orientation_.axis()));
            return Vector3(w.dot(axis)*axis);
        }
        default:
            return Vector3(Vector3::Zero());
    }
}


Foam::scalar Foam::fiberGrowSeeder::fractionAt(const scalar s) const
{
    return fibers_.volume(fibers_.size(), s)/region_.volume();
}


void Foam::fiberGrowSeeder::log
(
    const fiberGrowPacker::result& r,
    const double s,
    const double g,
    const size_t nPairs
) const
{
    Info<< "    grow sweep " << r.sweeps << ": radius scale " << s
        << " (volume fraction " << fractionAt(s) << "), growth " << g
        << ", largest overlap " << r.maxOverlap << ", energy "
        << r.energy << ", pairs " << label(nPairs) << ", dt " << r.dt
        << ", constrained " << label(r.nConstrained) << endl;
}


void Foam::fiberGrowSeeder::checkDone(const fiberGrowPacker::result& r) const
{
    if (r.done)
    {
        return;
    }
    FatalErrorInFunction
        << "packing grow: the fibers jammed (or growCoeffs/maxSweeps "
        << set_.maxSweeps << " ran out) at radius scale " << r.sReached
        << " of the drawn diameters, i.e. volume fraction "
        << fractionAt(r.sReached) << " of the target " << fractionAt(1)
        << " after " << r.sweeps << " sweeps (" << r.steps
        << " growth steps)." << nl
        << "Lower the target, or raise growCoeffs/maxSweeps." << nl
        << "Nothing was written." << exit(FatalError);
}


void Foam::fiberGrowSeeder::takePositions(const fiberGrowPacker& packer)
{
    for (label f = 0; f < fibers_.size(); ++f)
    {
        const point c(toFoam(packer.c[f]));
        const vector p(toFoam(packer.p[f]));
        const scalar L = fibers_.L[f];
        const scalar a = fibers_.a[f];
        fibers_.centre[f] = c;
        fibers_.dir[f] = p;
        if (!region_.contains(c, p, L, a))
        {
            FatalErrorInFunction
                << "packing grow: fiber " << f << " at " << c
                << " sticks out of the region after the growth" << nl
                << "Nothing was written." << abort(FatalError);
        }
        if (!region_.insideMesh(c, p, L, a, fibers_.nSeg[f]))
        {
            FatalErrorInFunction
                << "packing grow: fiber " << f << " at " << c
                << " moved out of the mesh (the region must lie within the"
                << " mesh for packing grow with method "
                << seedRegion::regionTypeNames[region_.type()] << ")" << nl
                << "Nothing was written." << exit(FatalError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberGrowSeeder::place(seedRandom& rng)
{
    placeThin(rng);

    const std::vector<double> L(fibers_.L.begin(), fibers_.L.end());
    const std::vector<double> a(fibers_.a.begin(), fibers_.a.end());
    const boundBox& bb = region_.bounds();
    fiberGrowPacker packer(L, a, toEigen(bb.min()), toEigen(bb.max()));
    const bool periodic[3] =
        {region_.periodic()[0], region_.periodic()[1], region_.periodic()[2]};
    packer.setPeriodic(periodic);
    for (label f = 0; f < fibers_.size(); ++f)
    {
        packer.c[f] = toEigen(fibers_.centre[f]);
        packer.p[f] = toEigen(fibers_.dir[f]);
    }

    Info<< "    grow from radius scale " << set_.s0 << " (volume fraction "
        << fractionAt(set_.s0) << "; " << nRedrawn_ << " directions"
        << " redrawn after " << set_.directionTries << " trials)" << endl;
    fiberGrowPacker::result r;
    try
    {
        r = run(packer);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << e.what() << nl << "Nothing was written." << exit(FatalError);
    }
    nSweeps_ = r.sweeps;
    checkDone(r);
    takePositions(packer);

    Info<< "    grown in " << r.sweeps << " sweeps, " << r.steps
        << " growth steps, " << r.builds << " pair-list builds; largest"
        << " overlap " << r.maxOverlap << " of the inflated contact" << endl;
}


fiberGrowPacker::result Foam::fiberGrowSeeder::run
(
    fiberGrowPacker& packer
) const
{
    return packer.run
    (
        set_,
        [this]
        (
            const int f, Vector3& c, Vector3& p,
            const Vector3& c0, const Vector3& p0
        )
        {
            return constrain(f, c, p, c0, p0);
        },
        [this](const Vector3& p, const Vector3& w)
        {
            return allowed(p, w);
        },
        walls(),
        [this](const fiberGrowPacker::result& r, double s, double g, size_t n)
        {
            log(r, s, g, n);
        }
    );
}


// ************************************************************************* //
