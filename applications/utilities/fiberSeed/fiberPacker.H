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

Usage
    fiberPacker packer(bounds, L, a);
    if (packer.fits(f, c, p)) { packer.insert(f, c, p); }

\*---------------------------------------------------------------------------*/

#ifndef fiberPacker_H
#define fiberPacker_H

#include "boundBox.H"
#include "scalarList.H"
#include "labelVector.H"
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

    //- Grid
    point origin_;
    scalar h_;
    int n_[3];
    std::vector<std::vector<int>> cells_;

    //- Scratch for a trial fiber's pieces
    mutable std::vector<piece> trial_;

    //- Grid indices of a point (clamped to the grid)
    void cellIndex(const fiberCore::Vector3& x, int ijk[3]) const;

    //- Call visit(r) for each placed piece r in the 27 grid cells around
    //  x (the neighbour stencil of the class description), in grid order;
    //  visit returns false to stop the walk. False: stopped
    template<class Visit>
    bool forEachNear(const fiberCore::Vector3& x, Visit&& visit) const
    {
        int ijk[3];
        cellIndex(x, ijk);
        const int i1 = std::min(ijk[0] + 1, n_[0] - 1);
        const int j1 = std::min(ijk[1] + 1, n_[1] - 1);
        const int k1 = std::min(ijk[2] + 1, n_[2] - 1);
        for (int i = std::max(ijk[0] - 1, 0); i <= i1; ++i)
        {
            for (int j = std::max(ijk[1] - 1, 0); j <= j1; ++j)
            {
                for (int k = std::max(ijk[2] - 1, 0); k <= k1; ++k)
                {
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

    //- The fibers' lengths and radii; the grid covers bounds
    fiberPacker
    (
        const boundBox& bounds,
        const scalarList& L,
        const scalarList& a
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
