/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberHalo.H"
#include "FixedList.H"
#include "Pstream.H"
#include "PstreamBuffers.H"
#include "scalarList.H"
#include "labelList.H"
#include <algorithm>
#include <cmath>
#include <cstdint>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- Doubles and labels per halo record
    const label nDoubles = 14;
    const label nLabels = 4;

    //- The axis box [lo, hi] grown by r meets [blo, bhi] on axis d, under
    //  some whole number of box lengths on a periodic axis
    bool axisMeets
    (
        const double lo,
        const double hi,
        const double r,
        const double blo,
        const double bhi,
        const bool periodic,
        const double L
    )
    {
        if (!periodic)
        {
            return lo - r <= bhi && hi + r >= blo;
        }
        // An integer n with lo + n L - r <= bhi and hi + n L + r >= blo
        return std::ceil((blo - hi - r)/L) <= std::floor((bhi - lo + r)/L);
    }

    void put(scalarList& b, label& i, const fiberCore::Vector3& x)
    {
        b[i++] = x[0];
        b[i++] = x[1];
        b[i++] = x[2];
    }

    fiberCore::Vector3 get(const scalarList& b, label& i)
    {
        const fiberCore::Vector3 x(b[i], b[i + 1], b[i + 2]);
        i += 3;
        return x;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberHalo::fiberHalo()
:
    nSent_(0),
    nExchanges_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fiberHalo::cellKey Foam::fiberHalo::cellOf
(
    const fiberCore::Vector3& c
) const
{
    // 21 bits an axis: periodic axes wrapped into [0, n), the others
    // offset (and clamped, which only merges far cells: more is sent)
    cellKey key = 0;
    for (int d = 0; d < 3; ++d)
    {
        const double x = std::floor(c[d]/h_[d]);
        long i = long(std::min(std::max(x, -1e6), 1e6));
        if (n_[d] > 0)
        {
            i = ((i % n_[d]) + n_[d]) % n_[d];
        }
        else
        {
            i = std::min(std::max(i + (1L << 20), 1L), (1L << 21) - 2);
        }
        key = (key << 21) | cellKey(i);
    }
    return key;
}


void Foam::fiberHalo::setGrid
(
    const double cell,
    const fiberCore::PeriodicBox& box
)
{
    for (int d = 0; d < 3; ++d)
    {
        // A periodic axis: a whole number of cells of at least cell
        n_[d] = box.periodic[d]
          ? std::max(1, int(std::floor(box.length[d]/cell))) : 0;
        h_[d] = box.periodic[d] ? box.length[d]/n_[d] : cell;
    }
}


void Foam::fiberHalo::exchange
(
    const std::vector<fiberCore::Segment>& segments,
    const std::vector<fiberCore::SegmentId>& keys,
    const std::vector<fiberCore::SegmentId>& ids,
    const std::vector<fiberCore::Vector3>& v,
    const std::vector<fiberCore::Vector3>& w,
    const double range,
    const double lMax,
    const fiberCore::PeriodicBox& box
)
{
    // The axis pairs within range have centres within lMax + range per
    // axis: in the same or adjacent cells of that edge
    setGrid(lMax + range, box);
    const List<FixedList<scalar, 6>> boxes(gatherBoxes(segments));

    // near[q]: the own segments within range of q's box; their cells go
    // to q, which sends those of its segments that lie in or next to them
    List<labelList> near(Pstream::nProcs());
    List<labelList> cells(Pstream::nProcs());
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci == Pstream::myProcNo())
        {
            continue;
        }
        near[proci] = nearBox(segments, boxes[proci], range, box);
        std::vector<cellKey> mine;
        for (const label k : near[proci])
        {
            mine.push_back(cellOf(segments[k].centre()));
        }
        std::sort(mine.begin(), mine.end());
        mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
        labelList& out = cells[proci];
        out.setSize(2*label(mine.size()));
        for (std::size_t q = 0; q < mine.size(); ++q)
        {
            // (two 32-bit halves of the 63-bit key)
            out[2*q] = label(mine[q] >> 32);
            out[2*q + 1] = label(mine[q] & 0xffffffffu);
        }
    }
    allToAll(cells);

    PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci == Pstream::myProcNo())
        {
            continue;
        }
        labelList send(near[proci].size());
        label m = 0;
        const std::unordered_set<cellKey> reach(dilate(cells[proci]));
        for (const label k : near[proci])
        {
            if (reach.count(cellOf(segments[k].centre())))
            {
                send[m++] = k;
            }
        }
        send.setSize(m);
        pack(pb, proci, send, segments, keys, ids, v, w);
    }
    pb.finishedSends();
    ++nExchanges_;
    unpack(pb);
}


Foam::List<Foam::FixedList<Foam::scalar, 6>> Foam::fiberHalo::gatherBoxes
(
    const std::vector<fiberCore::Segment>& segments
) const
{
    // The own segments' box on every processor (empty: lo > hi)
    List<FixedList<scalar, 6>> boxes(Pstream::nProcs());
    FixedList<scalar, 6>& mine = boxes[Pstream::myProcNo()];
    for (direction d = 0; d < 3; ++d)
    {
        mine[d] = GREAT;
        mine[d + 3] = -GREAT;
    }
    for (const fiberCore::Segment& s : segments)
    {
        const fiberCore::Vector3 e = s.end();
        for (direction d = 0; d < 3; ++d)
        {
            mine[d] = min(mine[d], scalar(std::min(s.x0[d], e[d])));
            mine[d + 3] = max(mine[d + 3], scalar(std::max(s.x0[d], e[d])));
        }
    }
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);
    return boxes;
}


Foam::labelList Foam::fiberHalo::nearBox
(
    const std::vector<fiberCore::Segment>& segments,
    const FixedList<scalar, 6>& b,
    const double range,
    const fiberCore::PeriodicBox& box
)
{
    DynamicList<label> near;
    for (label k = 0; k < label(segments.size()) && b[0] <= b[3]; ++k)
    {
        const fiberCore::Segment& s = segments[k];
        const fiberCore::Vector3 e = s.end();
        bool meets = true;
        for (int d = 0; d < 3 && meets; ++d)
        {
            meets = axisMeets
            (
                std::min(s.x0[d], e[d]), std::max(s.x0[d], e[d]), range,
                b[d], b[d + 3], box.periodic[d], box.length[d]
            );
        }
        if (meets)
        {
            near.append(k);
        }
    }
    return labelList(std::move(near));
}


std::unordered_set<Foam::fiberHalo::cellKey> Foam::fiberHalo::dilate
(
    const labelList& cells
) const
{
    // The cells in or next to the given ones (27 a cell; a periodic axis
    // wraps)
    std::unordered_set<cellKey> reach;
    for (label q = 0; q + 1 < cells.size(); q += 2)
    {
        const cellKey key =
            (cellKey(uint32_t(cells[q])) << 32) | cellKey(uint32_t(cells[q + 1]));
        long idx[3];
        for (int d = 2; d >= 0; --d)
        {
            idx[d] = long((key >> (21*(2 - d))) & ((1u << 21) - 1));
        }
        for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
            const int o[3] = {dx, dy, dz};
            cellKey k = 0;
            for (int d = 0; d < 3; ++d)
            {
                // (a non-periodic index stays inside its 21 bits: cellOf
                // keeps it off both ends)
                long i = idx[d] + o[d];
                if (n_[d] > 0)
                {
                    i = ((i % n_[d]) + n_[d]) % n_[d];
                }
                k = (k << 21) | cellKey(i);
            }
            reach.insert(k);
        }
    }
    return reach;
}


void Foam::fiberHalo::allToAll(List<labelList>& lists) const
{
    // Send lists[q] to q; receive into lists[p] what p sent
    PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci != Pstream::myProcNo())
        {
            UOPstream os(proci, pb);
            os << lists[proci];
        }
    }
    pb.finishedSends();
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci != Pstream::myProcNo())
        {
            UIPstream is(proci, pb);
            is >> lists[proci];
        }
    }
}


void Foam::fiberHalo::pack
(
    PstreamBuffers& pb,
    const label proci,
    const labelList& send,
    const std::vector<fiberCore::Segment>& segments,
    const std::vector<fiberCore::SegmentId>& keys,
    const std::vector<fiberCore::SegmentId>& ids,
    const std::vector<fiberCore::Vector3>& v,
    const std::vector<fiberCore::Vector3>& w
)
{
    const bool moving = !v.empty() && !w.empty();
    const label m = send.size();
    scalarList doubles(nDoubles*m);
    labelList labels(nLabels*m);
    label id = 0;
    label il = 0;
    for (const label k : send)
    {
        const fiberCore::Segment& s = segments[k];
        put(doubles, id, s.x0);
        put(doubles, id, s.p);
        doubles[id++] = s.l;
        doubles[id++] = s.a;
        put(doubles, id, moving ? v[k] : fiberCore::Vector3::Zero());
        put(doubles, id, moving ? w[k] : fiberCore::Vector3::Zero());
        labels[il++] = keys[k].fiber;
        labels[il++] = keys[k].index;
        labels[il++] = ids[k].fiber;
        labels[il++] = ids[k].index;
    }
    nSent_ += m;
    UOPstream os(proci, pb);
    os << doubles << labels;
}


void Foam::fiberHalo::unpack(PstreamBuffers& pb)
{
    segments_.clear();
    keys_.clear();
    ids_.clear();
    v_.clear();
    w_.clear();
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci == Pstream::myProcNo())
        {
            continue;
        }
        UIPstream is(proci, pb);
        scalarList doubles;
        labelList labels;
        is >> doubles >> labels;
        label id = 0;
        label il = 0;
        for (label q = 0; q < labels.size()/nLabels; ++q)
        {
            fiberCore::Segment s;
            s.x0 = get(doubles, id);
            s.p = get(doubles, id);
            s.l = doubles[id++];
            s.a = doubles[id++];
            segments_.push_back(s);
            v_.push_back(get(doubles, id));
            w_.push_back(get(doubles, id));
            keys_.push_back({int(labels[il]), int(labels[il + 1])});
            ids_.push_back({int(labels[il + 2]), int(labels[il + 3])});
            il += nLabels;
        }
    }
}


// ************************************************************************* //
