/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberPacker

Description
    Overlap test of straight fibers (capsules) against those already
    placed, in O(1) per trial: each fiber's axis is cut into pieces of
    length <= 2 d_max, and the pieces are binned by centre into a uniform
    grid over the region's bounding box with cell edge
    h >= 2 d_max + 1.25 d_max (grown so that there are at most 4e6 cells).
    Two pieces whose axes come closer than 1.25 (a_i + a_j) <= 1.25 d_max
    have centres within l_i/2 + l_j/2 + 1.25 d_max <= h, so a trial piece is compared with the
    pieces of its cell and the 26 around it: first by centre distance
    (< l_i/2 + l_j/2 + a_i + a_j), then by the exact axis-axis distance
    (fiberCore::closestPoints, MODEL.md "Contacts"). A fiber overlaps when
    any axis distance is < a_i + a_j (touching is allowed). Cutting a
    straight axis into pieces does not change its distance to another.

    The fibers (length L and radius a of each) are known in advance, so
    the pieces of fiber f have fixed indices; fibers can be removed and
    inserted again (the relaxation moves of fiberSeed).

    Periodic axes (a periodic box, seedRegion): the pieces are binned by
    their centres wrapped into the box, the grid's cells along the axis
    divide the period exactly (at least the edge above), the stencil wraps
    around (each cell visited once also when there are fewer than 3
    cells), and a placed piece is compared in its minimum image relative
    to the trial piece (the period exceeds twice the reach of two pieces
    plus the cut-off, so that image is the only one in range).

Usage
    fiberPacker packer(bounds, L, a);
    if (packer.fits(f, c, p)) { packer.insert(f, c, p); }

\*---------------------------------------------------------------------------*/

#ifndef fiberPacker_H
#define fiberPacker_H

#include "boundBox.H"
#include "scalarList.H"
#include "labelVector.H"
#include "FixedList.H"
#include <cmath>
#include "geometry/ClosestPoints.H"

#include <algorithm>
#include <vector>

namespace Foam
{

class fiberPacker
{
    //- One piece of a fiber's axis
    struct piece
    {
        fiberCore::Segment seg;
        fiberCore::Vector3 c;
        double reach;       //- l/2 + a
        int fiber;
        int cell;           //- -1: not placed
        int slot;           //- index in its cell's list
    };

    //- Per fiber: number of pieces, the first (fiber f owns
    //  [first_[f], first_[f + 1]))
    std::vector<int> first_;

    std::vector<piece> pieces_;

    //- Grid: origin, cell edge and cells per axis
    point origin_;
    scalar h_[3];
    int n_[3];

    //- Periodic axes and their periods (the bounds' extents)
    bool periodic_[3];
    fiberCore::Vector3 period_;

    //- The shift that brings r's centre to its image nearest to x
    fiberCore::Vector3 imageShift
    (
        const fiberCore::Vector3& x,
        const fiberCore::Vector3& r
    ) const
    {
        fiberCore::Vector3 s(fiberCore::Vector3::Zero());
        for (int i = 0; i < 3; ++i)
        {
            if (periodic_[i])
            {
                s[i] = period_[i]*std::round((x[i] - r[i])/period_[i]);
            }
        }
        return s;
    }
    std::vector<std::vector<int>> cells_;

    //- Scratch for a trial fiber's pieces
    mutable std::vector<piece> trial_;

    //- Grid indices of a point (clamped to the grid; wrapped on the
    //  periodic axes)
    void cellIndex(const fiberCore::Vector3& x, int ijk[3]) const;

    //- Call visit(r) for each placed piece r in the 27 grid cells around
    //  x (the neighbour stencil of the class description), in grid order;
    //  visit returns false to stop the walk. False: stopped
    template<class Visit>
    bool forEachNear(const fiberCore::Vector3& x, Visit&& visit) const
    {
        int ijk[3];
        cellIndex(x, ijk);
        // The stencil's cells per axis (wrapped on periodic axes, each
        // once)
        int idx[3][3];
        int cnt[3];
        for (int d = 0; d < 3; ++d)
        {
            cnt[d] = 0;
            for (int o = -1; o <= 1; ++o)
            {
                int m = ijk[d] + o;
                if (periodic_[d])
                {
                    m = ((m % n_[d]) + n_[d]) % n_[d];
                }
                else if (m < 0 || m >= n_[d])
                {
                    continue;
                }
                bool seen = false;
                for (int q = 0; q < cnt[d]; ++q)
                {
                    seen = seen || idx[d][q] == m;
                }
                if (!seen)
                {
                    idx[d][cnt[d]++] = m;
                }
            }
        }
        for (int ii = 0; ii < cnt[0]; ++ii)
        {
            const int i = idx[0][ii];
            for (int jj = 0; jj < cnt[1]; ++jj)
            {
                const int j = idx[1][jj];
                for (int kk = 0; kk < cnt[2]; ++kk)
                {
                    const int k = idx[2][kk];
                    for (const int o : cells_[(size_t(i)*n_[1] + j)*n_[2] + k])
                    {
                        if (!visit(pieces_[o]))
                        {
                            return false;
                        }
                    }
                }
            }
        }
        return true;
    }

    //- The least axis distance over (a_i + a_j) of the pieces [begin, end)
    //  to the placed pieces of other fibers, stopping below stop (capped
    //  at 1)
    scalar minRatio
    (
        const piece* begin,
        const piece* end,
        const label f,
        const scalar stop
    ) const;

    //- Set the pieces of fiber f (length L, radius a) along c, p into out
    void cut
    (
        const label f,
        const point& c,
        const vector& p,
        piece* out
    ) const;

public:

    //- The fibers' lengths and radii; the grid covers bounds, periodic
    //  along the axes given (period: the bounds' extent)
    fiberPacker
    (
        const boundBox& bounds,
        const scalarList& L,
        const scalarList& a,
        const FixedList<bool, 3>& periodic = FixedList<bool, 3>(false)
    );

    //- Whether fiber f (not placed) at c, p overlaps no placed fiber when
    //  all radii are scaled by scale <= 1
    bool fits
    (
        const label f,
        const point& c,
        const vector& p,
        const scalar scale = 1
    ) const;

    //- Overlap of fiber f (not placed) at c, p with the placed fibers,
    //  for radii inflated by inflate in [1, 1.25]: returns E = sum over
    //  piece pairs of (delta/s)^2, s = inflate (a_i + a_j), the overlap
    //  delta = s - axis distance > 0; push = sum of
    //  delta n (n: unit, from the other axis towards f's), torque = sum
    //  of (x - c) ^ (delta n) about the centre (x: f's closest point)
    scalar overlap
    (
        const label f,
        const point& c,
        const vector& p,
        const scalar inflate,
        vector& push,
        vector& torque
    ) const;

    //- Place fiber f at c, p
    void insert(const label f, const point& c, const vector& p);

    //- Take fiber f out
    void remove(const label f);

    //- Cells per axis
    labelVector nCells() const
    {
        return labelVector(n_[0], n_[1], n_[2]);
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
