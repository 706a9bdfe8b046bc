/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::CellList

Description
    Uniform cell-list neighbour search (docs/model.md "Neighbour search";
    dissertation 3.3): segments are binned by centre into cubic-ish cells of
    edge >= l_max + range, so any pair whose axes come closer than range has
    centres in the same or adjacent cells (27-cell stencil). Broad phase:
    axis-aligned boxes of the axes grown by range; narrow phase: exact
    closestPoints. Output: every pair i < j, not excluded (SegmentId), whose
    axis-axis distance (minimum periodic image) is < range, once, with its
    image shift, sorted by (i, j): the order, and so the contact forces'
    summation order, does not depend on the range or the cell layout.
    O(N): a counting sort into cells and a bounded stencil.

    Periodic axes: cell edge L/n with n = floor(L/bin) >= 1; the stencil
    offsets -1, 0, +1 are wrapped and de-duplicated, so n = 1 or 2 cells per
    axis give no duplicate pairs. The image is the minimum image of the
    centre separation, valid because L > 2 (l_max + range) is required.
    Non-periodic axes span the centres' bounding box; the total number of
    cells is capped at max(64, 2N) by growing the cells (still correct).

Usage
    CellList cells(range, box, 1);
    std::vector<NeighbourPair> pairs;
    cells.findPairs(segments, ids, pairs);

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_CellList_H
#define fiberCore_CellList_H

#include "neighbour/NeighbourPair.H"

#include <vector>

namespace fiberCore
{

class CellList
{
public:

    //- range: axis-axis distance below which a pair is listed [m];
    //  nExcluded: same-fiber index distance that is skipped (>= 0)
    CellList(double range, const PeriodicBox& box, int nExcluded = 1);

    //- All pairs closer than range (replaces the contents of out)
    void findPairs
    (
        const std::vector<Segment>& segments,
        const std::vector<SegmentId>& ids,
        std::vector<NeighbourPair>& out
    );

    //- The same, and each pair's axis-axis distance [m] (in out's order)
    void findPairs
    (
        const std::vector<Segment>& segments,
        const std::vector<SegmentId>& ids,
        std::vector<NeighbourPair>& out,
        std::vector<double>& distance
    );

    //- Change the search range [m] (> 0) for the next search
    void setRange(double range);

    //- Search range [m]
    double range() const
    {
        return range_;
    }

    //- Cells per axis of the last search
    const std::array<int, 3>& nCells() const
    {
        return n_;
    }

    //- Pairs that reached the narrow phase in the last search
    long nNarrow() const
    {
        return nNarrow_;
    }

private:

    //- A segment's search data, stored in cell order
    struct CellItem
    {
        Vector3 centre;
        Vector3 lo;
        Vector3 hi;
        int index;
        SegmentId id;
    };

    double range_;
    PeriodicBox box_;
    int nExcluded_;

    std::array<int, 3> n_ = {{1, 1, 1}};
    long nNarrow_ = 0;

    // Workspace, reused between searches
    std::vector<int> cellOf_;
    std::vector<int> cellStart_;
    std::vector<CellItem> items_;
    //- A pair found, with its axis-axis distance
    struct Found
    {
        NeighbourPair pair;
        double distance;
    };

    std::vector<Found> found_;
    std::vector<Found> sorted_;
    std::vector<Vector3> lo_;
    std::vector<Vector3> hi_;
    std::vector<Vector3> centre_;
    std::vector<Vector3> cc_;
};

} // End namespace fiberCore

#endif
