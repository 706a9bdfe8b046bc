/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberPacker.H"
#include "coreVectors.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The most cells of the grid
constexpr double maxCells = 4e6;

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberPacker::fiberPacker
(
    const boundBox& bounds,
    const scalarList& L,
    const scalarList& a,
    const FixedList<bool, 3>& periodic
)
:
    first_(L.size() + 1, 0),
    origin_(bounds.min()),
    period_(toEigen(bounds.span()))
{
    scalar aMax = 0;
    for (const scalar ai : a)
    {
        aMax = max(aMax, ai);
    }
    // Pieces of length <= 2 d_max; cell edge >= piece length + 1.25 d_max
    const scalar lPiece = 4*aMax;
    forAll(L, f)
    {
        first_[f + 1] =
            first_[f] + std::max(1, int(std::ceil(L[f]/lPiece - 1e-9)));
    }
    pieces_.resize(first_.back());
    for (piece& q : pieces_)
    {
        q.cell = -1;
        q.slot = -1;
    }
    forAll(L, f)
    {
        const int m = first_[f + 1] - first_[f];
        for (int k = 0; k < m; ++k)
        {
            piece& q = pieces_[first_[f] + k];
            q.seg.l = L[f]/m;
            q.seg.a = a[f];
            q.reach = 0.5*q.seg.l + a[f];
            q.fiber = int(f);
        }
    }

    const vector span(bounds.span());
    scalar h = 6.5*aMax;
    const scalar vol = span.x()*span.y()*span.z();
    if (vol/(h*h*h) > maxCells)
    {
        h = std::cbrt(vol/maxCells);
    }
    for (direction i = 0; i < 3; ++i)
    {
        periodic_[i] = periodic[i];
        if (periodic_[i])
        {
            // Whole cells of edge >= h over the period; the minimum image
            // is unique when the period exceeds twice the largest centre
            // distance of a pair in range (<= h: class description)
            if (span[i] < 2*h)
            {
                FatalErrorInFunction
                    << "periodic axis " << label(i) << ": the period "
                    << span[i] << " m is shorter than 13 fiber radii ("
                    << 2*h << " m)" << exit(FatalError);
            }
            n_[i] = std::max(1, int(std::floor(span[i]/h)));
            h_[i] = span[i]/n_[i];
        }
        else
        {
            n_[i] = std::max(1, int(std::ceil(span[i]/h)));
            h_[i] = h;
        }
    }
    cells_.resize(size_t(n_[0])*n_[1]*n_[2]);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberPacker::cellIndex
(
    const fiberCore::Vector3& x,
    int ijk[3]
) const
{
    for (direction i = 0; i < 3; ++i)
    {
        int k = int(std::floor((x[i] - origin_[i])/h_[i]));
        if (periodic_[i])
        {
            k = ((k % n_[i]) + n_[i]) % n_[i];
        }
        ijk[i] = std::min(std::max(k, 0), n_[i] - 1);
    }
}


void Foam::fiberPacker::cut
(
    const label f,
    const point& c,
    const vector& p,
    piece* out
) const
{
    // By value: out may be the fiber's own pieces
    const int m = first_[f + 1] - first_[f];
    const double l = pieces_[first_[f]].seg.l;
    const double a = pieces_[first_[f]].seg.a;
    const fiberCore::Vector3 pe(toEigen(p));
    const fiberCore::Vector3 start(toEigen(c) - (0.5*m*l)*pe);
    for (int k = 0; k < m; ++k)
    {
        piece& q = out[k];
        q.seg.x0 = start + (k*l)*pe;
        q.seg.p = pe;
        q.seg.l = l;
        q.seg.a = a;
        q.c = q.seg.centre();
        q.reach = 0.5*l + a;
        q.fiber = int(f);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::fiberPacker::minRatio
(
    const piece* begin,
    const piece* end,
    const label f,
    const scalar stop
) const
{
    // Pairs with an axis distance >= a_i + a_j cannot lower the ratio below
    // 1, and those below it lie within the 27 cells (class description)
    scalar ratio = 1;
    for (const piece* q = begin; q != end; ++q)
    {
        const bool walked = forEachNear(q->c, [&](const piece& r)
        {
            const double reach = q->reach + r.reach;
            const fiberCore::Vector3 sh(imageShift(q->c, r.c));
            if
            (
                r.fiber == f
             || (q->c - r.c - sh).squaredNorm() >= reach*reach
            )
            {
                return true;
            }
            const double contact = q->seg.a + r.seg.a;
            fiberCore::Segment rs(r.seg);
            rs.x0 += sh;
            const fiberCore::ClosestPoints cp =
                fiberCore::closestPoints(q->seg, rs);
            const double d2 = cp.G.squaredNorm();
            if (d2 < sqr(ratio*contact))
            {
                ratio = std::sqrt(d2)/contact;
                return ratio >= stop;
            }
            return true;
        });
        if (!walked)
        {
            return ratio;
        }
    }
    return ratio;
}


bool Foam::fiberPacker::fits
(
    const label f,
    const point& c,
    const vector& p,
    const scalar scale
) const
{
    const int m = first_[f + 1] - first_[f];
    trial_.resize(m);
    cut(f, c, p, trial_.data());
    return minRatio(trial_.data(), trial_.data() + m, f, scale) >= scale;
}


Foam::scalar Foam::fiberPacker::overlap
(
    const label f,
    const point& c,
    const vector& p,
    const scalar inflate,
    vector& push,
    vector& torque
) const
{
    const int m = first_[f + 1] - first_[f];
    trial_.resize(m);
    cut(f, c, p, trial_.data());
    const fiberCore::Vector3 ce(toEigen(c));

    double E = 0;
    fiberCore::Vector3 F(fiberCore::Vector3::Zero());
    fiberCore::Vector3 T(fiberCore::Vector3::Zero());
    for (const piece& q : trial_)
    {
        forEachNear(q.c, [&](const piece& r)
        {
            const double contact = inflate*(q.seg.a + r.seg.a);
            const double reach = 0.5*(q.seg.l + r.seg.l) + contact;
            const fiberCore::Vector3 sh(imageShift(q.c, r.c));
            if
            (
                r.fiber == f
             || (q.c - r.c - sh).squaredNorm() >= reach*reach
            )
            {
                return true;
            }
            fiberCore::Segment rs(r.seg);
            rs.x0 += sh;
            const fiberCore::ClosestPoints cp =
                fiberCore::closestPoints(q.seg, rs);
            const double dist = cp.G.norm();
            if (dist >= contact)
            {
                return true;
            }
            const double delta = contact - dist;
            E += sqr(delta/contact);
            // Crossing axes (dist 0): push along q's normal towards any
            // side, fixed by the geometry
            fiberCore::Vector3 n =
                (dist > 1e-12*contact)
              ? fiberCore::Vector3(-cp.G/dist)
              : q.seg.p.cross(r.seg.p);
            if (n.norm() < 1e-12)
            {
                n = q.seg.p.unitOrthogonal();
            }
            n.normalize();
            F += delta*n;
            T += (q.seg.at(cp.sA) - ce).cross(delta*n);
            return true;
        });
    }
    push = toFoam(F);
    torque = toFoam(T);
    return E;
}


void Foam::fiberPacker::insert
(
    const label f,
    const point& c,
    const vector& p
)
{
    piece* own = pieces_.data() + first_[f];
    cut(f, c, p, own);
    const int m = first_[f + 1] - first_[f];
    for (int k = 0; k < m; ++k)
    {
        int ijk[3];
        cellIndex(own[k].c, ijk);
        const int cell = (ijk[0]*n_[1] + ijk[1])*n_[2] + ijk[2];
        own[k].cell = cell;
        own[k].slot = int(cells_[cell].size());
        cells_[cell].push_back(first_[f] + k);
    }
}


void Foam::fiberPacker::remove(const label f)
{
    for (int o = first_[f]; o < first_[f + 1]; ++o)
    {
        piece& q = pieces_[o];
        auto& list = cells_[q.cell];
        // Swap with the last of the cell's list
        const int last = list.back();
        list[q.slot] = last;
        pieces_[last].slot = q.slot;
        list.pop_back();
        q.cell = -1;
        q.slot = -1;
    }
}


// ************************************************************************* //
