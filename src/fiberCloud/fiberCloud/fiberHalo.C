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
#include <cmath>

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

void Foam::fiberHalo::exchange
(
    const std::vector<fiberCore::Segment>& segments,
    const std::vector<fiberCore::SegmentId>& keys,
    const std::vector<fiberCore::SegmentId>& ids,
    const std::vector<fiberCore::Vector3>& v,
    const std::vector<fiberCore::Vector3>& w,
    const double range,
    const fiberCore::PeriodicBox& box
)
{
    const label n = label(segments.size());
    const bool moving = !v.empty() && !w.empty();

    // The own segments' box on every processor (empty: lo > hi)
    List<FixedList<scalar, 6>> boxes(Pstream::nProcs());
    FixedList<scalar, 6>& mine = boxes[Pstream::myProcNo()];
    for (direction d = 0; d < 3; ++d)
    {
        mine[d] = GREAT;
        mine[d + 3] = -GREAT;
    }
    std::vector<fiberCore::Vector3> lo(n), hi(n);
    for (label k = 0; k < n; ++k)
    {
        const fiberCore::Vector3 e = segments[k].end();
        lo[k] = segments[k].x0.cwiseMin(e);
        hi[k] = segments[k].x0.cwiseMax(e);
        for (direction d = 0; d < 3; ++d)
        {
            mine[d] = min(mine[d], scalar(lo[k][d]));
            mine[d + 3] = max(mine[d + 3], scalar(hi[k][d]));
        }
    }
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);

    PstreamBuffers pb(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci == Pstream::myProcNo())
        {
            continue;
        }
        const FixedList<scalar, 6>& b = boxes[proci];
        labelList send(n);
        label m = 0;
        for (label k = 0; k < n && b[0] <= b[3]; ++k)
        {
            bool meets = true;
            for (int d = 0; d < 3 && meets; ++d)
            {
                meets = axisMeets
                (
                    lo[k][d], hi[k][d], range, b[d], b[d + 3],
                    box.periodic[d], box.length[d]
                );
            }
            if (meets)
            {
                send[m++] = k;
            }
        }
        scalarList doubles(nDoubles*m);
        labelList labels(nLabels*m);
        label id = 0;
        label il = 0;
        for (label q = 0; q < m; ++q)
        {
            const label k = send[q];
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
    pb.finishedSends();
    ++nExchanges_;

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
