/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowSampler.H"
#include "periodicShifts.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- s = (1 - w) s + w b
    void blend
    (
        fiberCore::FlowSample& s,
        const fiberCore::FlowSample& b,
        const double w
    )
    {
        s.u = (1 - w)*s.u + w*b.u;
        s.Omega = (1 - w)*s.Omega + w*b.Omega;
        s.eta = (1 - w)*s.eta + w*b.eta;
        s.gradU = (1 - w)*s.gradU + w*b.gradU;
        s.hasGradU = s.hasGradU && b.hasGradU;
    }

    //- Squared distance from pt to the segment x + s p, s in [0, l]
    double distSqr
    (
        const fiberCore::Vector3& pt,
        const fiberCore::Vector3& x,
        const fiberCore::Vector3& p,
        const double l
    )
    {
        const double s = std::min(std::max((pt - x).dot(p), 0.0), l);
        return (pt - x - s*p).squaredNorm();
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::flowSampler::locate
(
    const point& pt,
    const label hint,
    point& at
) const
{
    at = pt;
    label celli = -1;
    if (hint >= 0)
    {
        celli = search_.findCell(pt, hint);
    }
    if (celli < 0)
    {
        celli = search_.findCell(pt, -1);
    }
    for (const vector& shift : shifts_)
    {
        if (celli >= 0)
        {
            break;
        }
        at = pt + shift;
        celli = search_.findCell(at, -1);
    }
    return celli;
}


Foam::label Foam::flowSampler::segmentCell(const int k) const
{
    if (segCell_[k] != -2)
    {
        return segCell_[k];
    }
    const fiberCore::Vector3 c = x_[k] + 0.5*l_[k]*p_[k];
    const point pc(c.x(), c.y(), c.z());
    label celli = -1;
    if (sameMesh_ && fiberCells_[k] >= 0)
    {
        celli = fiberCells_[k];
    }
    else
    {
        point at;
        celli = locate(pc, seed_, at);
        if (celli < 0)
        {
            ++nOutside_;
            celli = search_.findNearestCell(pc, -1);
        }
    }

    // The particle lies in the mesh, the unwrapped chain may not: the
    // image of the centre closest to the cell centre
    const point& cc = flowMesh_.C()[celli];
    vector best(Zero);
    for (const vector& shift : shifts_)
    {
        if (magSqr(pc + shift - cc) < magSqr(pc + best - cc))
        {
            best = shift;
        }
    }
    segCell_[k] = celli;
    segShift_[k] = best;
    return celli;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowSampler::flowSampler
(
    const fvMesh& flowMesh,
    const fvMesh& fiberMesh
)
:
    flowMesh_(flowMesh),
    search_(flowMesh),
    shifts_(periodicShifts(flowMesh)),
    sameMesh_(&flowMesh == &fiberMesh),
    seed_(-1),
    x_(nullptr),
    p_(nullptr),
    l_(nullptr),
    nSeg_(0),
    nOutside_(0)
{
    if (!sameMesh_ && flowMesh.nCells() == fiberMesh.nCells())
    {
        const scalar tol = 1e-9*mag(flowMesh.bounds().span());
        sameMesh_ =
            max(mag(flowMesh.cellCentres() - fiberMesh.cellCentres())) <= tol;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::flowSampler::setFiber
(
    const labelUList& cells,
    const fiberCore::Vector3* x,
    const fiberCore::Vector3* p,
    const double* l
) const
{
    nSeg_ = cells.size();
    fiberCells_.assign(cells.begin(), cells.end());
    x_ = x;
    p_ = p;
    l_ = l;
    segCell_.assign(nSeg_, -2);
    segShift_.assign(nSeg_, Zero);
    seed_ = (sameMesh_ && nSeg_) ? cells[0] : -1;
}


void Foam::flowSampler::sample
(
    const interpolationModel& a,
    const interpolationModel* b,
    const scalar wb,
    const fiberCore::Vector3* x,
    const int n,
    fiberCore::FlowSample* out
) const
{
    fiberCore::FlowSample sb;
    label hint = seed_;
    int k = 0;
    for (int q = 0; q < n; ++q)
    {
        const point pt(x[q].x(), x[q].y(), x[q].z());
        fiberCore::FlowSample& s = out[q];

        point at = pt;
        label celli = -1;
        if (!a.perPoint() && nSeg_)
        {
            // The nearest segment, forward along the chain
            while
            (
                k + 1 < nSeg_
             && distSqr(x[q], x_[k + 1], p_[k + 1], l_[k + 1])
              < distSqr(x[q], x_[k], p_[k], l_[k])
            )
            {
                ++k;
            }
            celli = segmentCell(k);
            at = pt + segShift_[k];
        }
        else
        {
            // Fast path: in the previous point's cell, else in the cell
            // of the point's segment (its particle's cell, same mesh
            // only): bit for bit the sample of the search below when the
            // point (or its periodic image) is in that cell
            label fast = -1;
            if (hint >= 0 && a.sampleInCell(pt, hint, s))
            {
                fast = hint;
            }
            else if (sameMesh_ && nSeg_)
            {
                while
                (
                    k + 1 < nSeg_
                 && distSqr(x[q], x_[k + 1], p_[k + 1], l_[k + 1])
                  < distSqr(x[q], x_[k], p_[k], l_[k])
                )
                {
                    ++k;
                }
                // (an unwrapped point beyond a cyclic patch: its image
                // next to the segment's cell, the one image in the mesh)
                if (fiberCells_[k] >= 0)
                {
                    const label segCell = segmentCell(k);
                    const point image(pt + segShift_[k]);
                    if
                    (
                        (segCell != hint || segShift_[k] != vector::zero)
                     && a.sampleInCell(image, segCell, s)
                    )
                    {
                        fast = segCell;
                        at = image;
                    }
                }
            }
            if (fast >= 0)
            {
                if (b)
                {
                    if (!b->sampleInCell(at, fast, sb))
                    {
                        b->sample(at, fast, sb);
                    }
                    blend(s, sb, wb);
                }
                hint = fast;
                continue;
            }
            celli = locate(pt, hint, at);
            if (celli < 0)
            {
                // Outside the domain: nearest cell centre value
                ++nOutside_;
                const label nearest = search_.findNearestCell(pt, -1);
                a.cellValue(nearest, s);
                if (b)
                {
                    b->cellValue(nearest, sb);
                    blend(s, sb, wb);
                }
                continue;
            }
            hint = celli;
        }

        a.sample(at, celli, s);
        if (b)
        {
            b->sample(at, celli, sb);
            blend(s, sb, wb);
        }
    }
}


// ************************************************************************* //
