/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberRsaSeeder.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// relax: the positions tried for each fiber that goes in overlapping
constexpr Foam::label insertTrials = 20;

// relax: the moves see radii inflated by 2 %, so that the descent need
// not converge to the last digit: overlaps below 2 % of the inflated
// contact distance are no real overlaps
constexpr Foam::scalar inflate = 1.02;

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberRsaSeeder::fiberRsaSeeder
(
    const seedRegion& region,
    const seedOrientation& orientation,
    seedFibers& fibers,
    const settings& set
)
:
    region_(region),
    orientation_(orientation),
    fibers_(fibers),
    set_(set),
    packer_(region.bounds(), fibers.L, fibers.a, region.periodic()),
    spacing_(0),
    latticeOrigin_(Zero),
    e1_(Zero),
    e2_(Zero),
    nAttempts_(0),
    nRsa_(fibers.size()),
    nSweeps_(0),
    energy_(0),
    nOverlapping_(0)
{
    Info<< "Overlap grid " << packer_.nCells() << " cells" << nl;

    // Lattice: lines (aligned) or planes (planar) of spacing just over
    // d_max, through a point a_max inside the lower bounding-box corner
    scalar dMax = 0;
    forAll(fibers_.a, f)
    {
        dMax = max(dMax, 2*fibers_.a[f]);
    }
    spacing_ = dMax*(1 + 1e-9);
    latticeOrigin_ = region_.bounds().min() + vector::one*0.5*spacing_;
    const vector axis(orientation_.axis());
    const vector t =
        (mag(axis.x()) < 0.9) ? vector(1, 0, 0) : vector(0, 1, 0);
    e1_ = t - (t & axis)*axis;
    e1_ /= mag(e1_);
    e2_ = axis ^ e1_;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::point Foam::fiberRsaSeeder::snap(const point& c) const
{
    const vector axis(orientation_.axis());
    const vector r(c - latticeOrigin_);
    if (orientation_.type() == seedOrientation::orientationType::aligned)
    {
        // Hexagonal lattice in the (e1, e2) plane
        const scalar u = r & e1_;
        const scalar v = r & e2_;
        const scalar row = std::sqrt(3.0)/2*spacing_;
        const scalar j = std::round(v/row);
        const scalar i = std::round((u - 0.5*j*spacing_)/spacing_);
        return point
        (
            c + ((i + 0.5*j)*spacing_ - u)*e1_ + (j*row - v)*e2_
        );
    }
    const scalar w = r & axis;
    return point(c + (std::round(w/spacing_)*spacing_ - w)*axis);
}


bool Foam::fiberRsaSeeder::accepted
(
    const label f,
    const point& c,
    const vector& p
) const
{
    const scalar L = fibers_.L[f];
    const scalar a = fibers_.a[f];
    return
        region_.contains(c, p, L, a)
     && packer_.fits(f, c, p)
     && region_.insideMesh(c, p, L, a, fibers_.nSeg[f]);
}


Foam::scalar Foam::fiberRsaSeeder::volumeFraction(const label nPlaced) const
{
    return fibers_.volume(nPlaced)/region_.volume();
}


bool Foam::fiberRsaSeeder::placeFree(const label f, seedRandom& rng)
{
    const scalar L = fibers_.L[f];
    const scalar a = fibers_.a[f];
    const label n = fibers_.size();
    for (label tries = 1; ; ++tries)
    {
        ++nAttempts_;
        const vector p(orientation_.sample(rng));
        point c;
        if (region_.sampleCentre(p, L, a, rng, c))
        {
            if (set_.packing == packingType::lattice)
            {
                c = snap(c);
            }
            if (accepted(f, c, p))
            {
                fibers_.centre[f] = c;
                fibers_.dir[f] = p;
                packer_.insert(f, c, p);
                return true;
            }
        }
        if (tries < set_.maxAttempts)
        {
            continue;
        }
        if (set_.packing == packingType::relax)
        {
            nRsa_ = f;
            Info<< "    RSA found no room for fiber " << f << " after "
                << set_.maxAttempts << " trials at volume fraction "
                << volumeFraction(f) << ": the remaining " << n - f
                << " fibers go in overlapping, then relax" << endl;
            return false;
        }
        FatalErrorInFunction
            << "No room for fiber " << f << " (L " << L << ", d " << 2*a
            << ") after maxAttempts " << set_.maxAttempts << " trials:"
            << " placed " << f << " of " << n << " fibers, volume fraction"
            << " reached " << volumeFraction(f) << " (target "
            << set_.vTarget/region_.volume() << ") after " << nAttempts_
            << " attempts." << nl
            << "The packing is saturated: lower the target, raise"
            << " maxAttempts, or use packing lattice (aligned, planar) or"
            << " relax." << nl
            << "Nothing was written." << exit(FatalError);
    }
}


void Foam::fiberRsaSeeder::placeOverlapping(const label f, seedRandom& rng)
{
    const scalar L = fibers_.L[f];
    const scalar a = fibers_.a[f];
    scalar best = GREAT;
    for (label trial = 0; trial < insertTrials || best == GREAT; ++trial)
    {
        ++nAttempts_;
        const vector p(orientation_.sample(rng));
        point c;
        vector F, T;
        if
        (
            region_.sampleCentre(p, L, a, rng, c)
         && region_.contains(c, p, L, a)
         && region_.insideMesh(c, p, L, a, fibers_.nSeg[f])
        )
        {
            const scalar E = packer_.overlap(f, c, p, 1, F, T);
            if (E < best)
            {
                best = E;
                fibers_.centre[f] = c;
                fibers_.dir[f] = p;
            }
        }
        if (trial >= set_.maxAttempts)
        {
            FatalErrorInFunction
                << "No position inside the region and mesh for fiber " << f
                << " (L " << L << ", d " << 2*a << ") in maxAttempts "
                << set_.maxAttempts << " trials" << exit(FatalError);
        }
    }
    packer_.insert(f, fibers_.centre[f], fibers_.dir[f]);
}


void Foam::fiberRsaSeeder::countOverlaps()
{
    energy_ = 0;
    nOverlapping_ = 0;
    vector F, T;
    for (label f = 0; f < fibers_.size(); ++f)
    {
        const point& c = fibers_.centre[f];
        const vector& p = fibers_.dir[f];
        packer_.remove(f);
        const scalar E = packer_.overlap(f, c, p, 1, F, T);
        packer_.insert(f, c, p);
        energy_ += 0.5*E;
        nOverlapping_ += (E > 0);
    }
}


void Foam::fiberRsaSeeder::relaxFiber(const label f, seedRandom& rng)
{
    const scalar L = fibers_.L[f];
    const scalar a = fibers_.a[f];
    point& centre = fibers_.centre[f];
    vector& dir = fibers_.dir[f];

    packer_.remove(f);
    vector F, T;
    const scalar E0 = packer_.overlap(f, centre, dir, inflate, F, T);
    if (E0 > 0)
    {
        const scalar h = 0.5*L;
        for (label trial = 0; trial < 2; ++trial)
        {
            // The push (first), else a random move of its size
            const scalar size = mag(F) + 1e-3*a;
            point c(centre + 0.1*size*rng.normalVector());
            vector p(dir);
            if (trial == 0)
            {
                c += 0.55*F;
                p = orientation_.rotate(p, (0.55/sqr(h))*T);
            }
            else
            {
                p = orientation_.perturb(p, size/h, rng);
            }
            vector F1, T1;
            if
            (
                region_.contains(c, p, L, a)
             && packer_.overlap(f, c, p, inflate, F1, T1) < E0
             && region_.insideMesh(c, p, L, a, fibers_.nSeg[f])
            )
            {
                centre = c;
                dir = p;
                break;
            }
        }
    }
    packer_.insert(f, centre, dir);
}


void Foam::fiberRsaSeeder::relax(seedRandom& rng)
{
    // Zero-temperature descent of the total overlap energy: a move is kept
    // when the fiber's own energy falls
    countOverlaps();
    while (nOverlapping_ > 0)
    {
        if (nSweeps_ >= set_.maxSweeps)
        {
            FatalErrorInFunction
                << nOverlapping_ << " of " << fibers_.size() << " fibers"
                << " still overlap after maxSweeps " << set_.maxSweeps
                << " relaxation sweeps (overlap energy " << energy_ << "):"
                << " the target volume fraction "
                << set_.vTarget/region_.volume() << " was not reached."
                << " Plain RSA reached " << volumeFraction(nRsa_) << " ("
                << nRsa_ << " fibers) after " << nAttempts_ << " attempts."
                << nl << "Lower the target or raise maxSweeps." << nl
                << "Nothing was written." << exit(FatalError);
        }
        for (label f = 0; f < fibers_.size(); ++f)
        {
            relaxFiber(f, rng);
        }
        ++nSweeps_;
        countOverlaps();
        if (nSweeps_ % 20 == 0 || nOverlapping_ == 0)
        {
            Info<< "    relaxation sweep " << nSweeps_ << ": "
                << nOverlapping_ << " fibers overlap, energy " << energy_
                << endl;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberRsaSeeder::place(seedRandom& rng)
{
    // relax: the fibers from the first that finds no room on go in
    // overlapping
    const label n = fibers_.size();
    const label logEvery = max(label(1), n/10);
    for (label f = 0; f < n; ++f)
    {
        if (f >= nRsa_ || !placeFree(f, rng))
        {
            placeOverlapping(f, rng);
        }
        if ((f + 1) % logEvery == 0 || f + 1 == n)
        {
            Info<< "    placed " << f + 1 << " of " << n
                << ", volume fraction " << volumeFraction(f + 1)
                << ", attempts " << nAttempts_ << endl;
        }
    }

    if (set_.packing == packingType::relax)
    {
        relax(rng);
    }
}


// ************************************************************************* //
