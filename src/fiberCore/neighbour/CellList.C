/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "neighbour/CellList.H"
#include "geometry/ClosestPoints.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

fiberCore::CellList::CellList
(
    double range,
    const PeriodicBox& box,
    int nExcluded
)
:
    range_(range),
    box_(box),
    nExcluded_(nExcluded)
{
    if (!(range > 0.0))
    {
        throw std::invalid_argument("CellList: range must be > 0");
    }
}


void fiberCore::CellList::setRange(double range)
{
    if (!(range > 0.0))
    {
        throw std::invalid_argument("CellList: range must be > 0");
    }
    range_ = range;
}


void fiberCore::CellList::findPairs
(
    const std::vector<Segment>& segments,
    const std::vector<SegmentId>& ids,
    std::vector<NeighbourPair>& out
)
{
    std::vector<double> distance;
    findPairs(segments, ids, out, distance);
}


void fiberCore::CellList::findPairs
(
    const std::vector<Segment>& segments,
    const std::vector<SegmentId>& ids,
    std::vector<NeighbourPair>& out,
    std::vector<double>& distance
)
{
    out.clear();
    distance.clear();
    found_.clear();
    found_.reserve(8*segments.size());
    nNarrow_ = 0;
    const int N = static_cast<int>(segments.size());
    if (N < 2)
    {
        return;
    }
    if (static_cast<int>(ids.size()) != N)
    {
        throw std::invalid_argument("CellList: ids and segments differ in size");
    }

    // Per-segment centre and axis box
    centre_.resize(N);
    lo_.resize(N);
    hi_.resize(N);
    double lMax = 0.0;
    Vector3 cMin = Vector3::Constant(HUGE_VAL);
    Vector3 cMax = Vector3::Constant(-HUGE_VAL);
    for (int k = 0; k < N; ++k)
    {
        const Segment& s = segments[k];
        const Vector3 e = s.end();
        centre_[k] = 0.5*(s.x0 + e);
        lo_[k] = s.x0.cwiseMin(e);
        hi_[k] = s.x0.cwiseMax(e);
        lMax = std::max(lMax, s.l);
        cMin = cMin.cwiseMin(centre_[k]);
        cMax = cMax.cwiseMax(centre_[k]);
    }

    // Cell edge: any pair within range has centre separation
    // <= (lA + lB)/2 + range <= lMax + range per axis
    double bin = lMax + range_;
    for (int d = 0; d < 3; ++d)
    {
        if (box_.periodic[d] && !(box_.length[d] > 2.0*bin))
        {
            throw std::invalid_argument
            (
                "CellList: periodic length " + std::to_string(box_.length[d])
              + " on axis " + std::to_string(d)
              + " must exceed 2 (l_max + range) = " + std::to_string(2.0*bin)
            );
        }
    }

    std::array<double, 3> h;
    const double maxCells = std::max(64.0, 2.0*N);
    for (;;)
    {
        // Counts in double first: a sparse non-periodic extent must not
        // overflow int before the cap grows the cells
        std::array<double, 3> nd;
        for (int d = 0; d < 3; ++d)
        {
            nd[d] = box_.periodic[d]
                ? std::max(1.0, std::floor(box_.length[d]/bin))
                : std::floor((cMax[d] - cMin[d])/bin) + 1.0;
        }
        if (nd[0]*nd[1]*nd[2] <= maxCells)
        {
            for (int d = 0; d < 3; ++d)
            {
                n_[d] = static_cast<int>(nd[d]);
                h[d] = box_.periodic[d] ? box_.length[d]/n_[d] : bin;
            }
            break;
        }
        bin *= 1.25;
    }
    const int nTotal = n_[0]*n_[1]*n_[2];

    auto axisCell = [&](int d, double c) -> int
    {
        if (box_.periodic[d])
        {
            int k = static_cast<int>(std::floor(c/h[d])) % n_[d];
            return (k < 0) ? k + n_[d] : k;
        }
        const int k = static_cast<int>((c - cMin[d])/h[d]);
        return std::min(std::max(k, 0), n_[d] - 1);
    };

    // Counting sort of the segments into cells
    cellOf_.resize(N);
    cellStart_.assign(nTotal + 1, 0);
    for (int k = 0; k < N; ++k)
    {
        const Vector3& c = centre_[k];
        const int cell =
            axisCell(0, c[0]) + n_[0]*(axisCell(1, c[1]) + n_[1]*axisCell(2, c[2]));
        cellOf_[k] = cell;
        ++cellStart_[cell + 1];
    }
    for (int c = 0; c < nTotal; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    // Segments in cell order, so that a cell's candidates are contiguous
    items_.resize(N);
    {
        std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
        for (int k = 0; k < N; ++k)
        {
            items_[fill[cellOf_[k]]++] =
                CellItem{centre_[k], lo_[k], hi_[k], k, ids[k]};
        }
    }

    // Minimum image by truncation (cheaper than std::round, same result
    // away from the exact half-box tie, which L > 2 bin excludes)
    std::array<double, 3> invL{{0.0, 0.0, 0.0}};
    for (int d = 0; d < 3; ++d)
    {
        invL[d] = box_.periodic[d] ? 1.0/box_.length[d] : 0.0;
    }
    auto imageShift = [&](const Vector3& dc) -> Vector3
    {
        Vector3 sh = Vector3::Zero();
        for (int d = 0; d < 3; ++d)
        {
            if (box_.periodic[d])
            {
                const double x = dc[d]*invL[d];
                sh[d] = -box_.length[d]*static_cast<double>
                (
                    static_cast<long>(x + ((x >= 0.0) ? 0.5 : -0.5))
                );
            }
        }
        return sh;
    };

    // Stencil neighbours per axis: wrapped and de-duplicated
    auto axisNeighbours = [&](int d, int k, int* nb) -> int
    {
        int m = 0;
        for (int o = -1; o <= 1; ++o)
        {
            int q = k + o;
            if (box_.periodic[d])
            {
                q = ((q % n_[d]) + n_[d]) % n_[d];
            }
            else if (q < 0 || q >= n_[d])
            {
                continue;
            }
            bool seen = false;
            for (int r = 0; r < m; ++r)
            {
                seen = seen || (nb[r] == q);
            }
            if (!seen)
            {
                nb[m++] = q;
            }
        }
        return m;
    };

    const double range2 = range_*range_;
    const double reach2 = (lMax + range_)*(lMax + range_);

    // The centres in cell order, and the minimum image per axis as plain
    // numbers (zero on open axes), for the candidates' first test. That
    // test is symmetric to the bit (rounding a separation and its negative
    // to the nearest box length is symmetric, and so is the sum of
    // squares), so it does not matter which way round a pair meets it
    cc_.resize(N);
    for (int q = 0; q < N; ++q)
    {
        cc_[q] = items_[q].centre;
    }
    double Lp[3], iLp[3];
    for (int d = 0; d < 3; ++d)
    {
        Lp[d] = box_.periodic[d] ? box_.length[d] : 0.0;
        iLp[d] = invL[d];
    }
    auto wrapped = [](double x, double L, double iL)
    {
        const double t = x*iL;
        return x - L*static_cast<double>
        (
            static_cast<long>(t + ((t >= 0.0) ? 0.5 : -0.5))
        );
    };

    // A candidate that passed the centre test, oriented from the lower
    // index i to j, as the full-stencil search with its j > i test did:
    // the image shift, the broad and the narrow phase are the same
    // computation to the bit
    auto test = [&](const CellItem& P, const CellItem& Q)
    {
        const bool pFirst = P.index < Q.index;
        const CellItem& I = pFirst ? P : Q;
        const CellItem& J = pFirst ? Q : P;
        if (excludedPair(I.id, J.id, nExcluded_))
        {
            return;
        }
        const Vector3 dc = J.centre - I.centre;
        const Vector3 shift = imageShift(dc);

        // Broad phase: axis boxes grown by range
        const Vector3 iLo = I.lo.array() - range_;
        const Vector3 iHi = I.hi.array() + range_;
        if
        (
            ((J.lo + shift).array() > iHi.array()).any()
         || ((J.hi + shift).array() < iLo.array()).any()
        )
        {
            return;
        }

        // Narrow phase
        ++nNarrow_;
        Segment B = segments[J.index];
        B.x0 += shift;
        const ClosestPoints cp = closestPoints(segments[I.index], B);
        const double G2 = cp.G.squaredNorm();
        if (G2 < range2)
        {
            found_.push_back
            (
                Found{NeighbourPair{I.index, J.index, shift}, std::sqrt(G2)}
            );
        }
    };

    // The candidates q0 <= q < q1 of item qi: centres farther than
    // lMax + range (minimum image) cannot be in range
    const bool px = box_.periodic[0];
    const bool py = box_.periodic[1];
    const bool pz = box_.periodic[2];
    auto scan = [&](const int qi, const int q0, const int q1)
    {
        const Vector3 ci = cc_[qi];
        for (int q = q0; q < q1; ++q)
        {
            const Vector3& cq = cc_[q];
            double dx = cq[0] - ci[0];
            double dy = cq[1] - ci[1];
            double dz = cq[2] - ci[2];
            // (loop-invariant: the compiler takes the tests out of the loop)
            if (px) dx = wrapped(dx, Lp[0], iLp[0]);
            if (py) dy = wrapped(dy, Lp[1], iLp[1]);
            if (pz) dz = wrapped(dz, Lp[2], iLp[2]);
            if (dx*dx + dy*dy + dz*dz <= reach2)
            {
                test(items_[qi], items_[q]);
            }
        }
    };

    // Half stencil: each unordered pair of neighbouring cells once (the
    // wrapped, de-duplicated stencil is symmetric: visit c' > c only), and
    // each pair of items within a cell once. Every unordered segment pair
    // of neighbouring cells is tested exactly once, without the full
    // stencil's second visit and its unpredictable j > i branch
    std::array<int, 27> later;
    for (int cell = 0; cell < nTotal; ++cell)
    {
        const int begin = cellStart_[cell];
        const int end = cellStart_[cell + 1];
        if (begin == end)
        {
            continue;
        }
        const int kx = cell % n_[0];
        const int ky = (cell/n_[0]) % n_[1];
        const int kz = cell/(n_[0]*n_[1]);
        int nbx[3], nby[3], nbz[3];
        const int mx = axisNeighbours(0, kx, nbx);
        const int my = axisNeighbours(1, ky, nby);
        const int mz = axisNeighbours(2, kz, nbz);
        int nLater = 0;
        for (int az = 0; az < mz; ++az)
        for (int ay = 0; ay < my; ++ay)
        for (int ax = 0; ax < mx; ++ax)
        {
            const int c = nbx[ax] + n_[0]*(nby[ay] + n_[1]*nbz[az]);
            if (c > cell && cellStart_[c] < cellStart_[c + 1])
            {
                later[nLater++] = c;
            }
        }
        for (int qi = begin; qi < end; ++qi)
        {
            scan(qi, qi + 1, end);
            for (int m = 0; m < nLater; ++m)
            {
                scan(qi, cellStart_[later[m]], cellStart_[later[m] + 1]);
            }
        }
    }

    // Counting sort by i, then by j within each i (few partners: an
    // insertion sort): the contact loop walks the segments in order, and
    // the order of the pairs is independent of the cell layout
    cellStart_.assign(N + 1, 0);
    for (const Found& f : found_)
    {
        ++cellStart_[f.pair.i + 1];
    }
    for (int k = 0; k < N; ++k)
    {
        cellStart_[k + 1] += cellStart_[k];
    }
    sorted_.resize(found_.size());
    for (const Found& f : found_)
    {
        sorted_[cellStart_[f.pair.i]++] = f;
    }
    std::size_t begin = 0;
    for (std::size_t q = 1; q <= sorted_.size(); ++q)
    {
        if (q == sorted_.size() || sorted_[q].pair.i != sorted_[begin].pair.i)
        {
            for (std::size_t r = begin + 1; r < q; ++r)
            {
                const Found f = sorted_[r];
                std::size_t t = r;
                for (; t > begin && sorted_[t - 1].pair.j > f.pair.j; --t)
                {
                    sorted_[t] = sorted_[t - 1];
                }
                sorted_[t] = f;
            }
            begin = q;
        }
    }
    out.resize(sorted_.size());
    distance.resize(sorted_.size());
    for (std::size_t q = 0; q < sorted_.size(); ++q)
    {
        out[q] = sorted_[q].pair;
        distance[q] = sorted_[q].distance;
    }
}
