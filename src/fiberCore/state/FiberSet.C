/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "state/FiberSet.H"
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fiberCore
{

double FiberMaterial::areaMoment() const
{
    return M_PI*d*d*d*d/64.0;
}


int FiberSet::addFiber
(
    const Vector3& x0,
    const std::vector<Vector3>& dirs,
    const std::vector<double>& lengths,
    const FiberMaterial& m,
    long fiberId,
    bool normalise
)
{
    const int N = int(dirs.size());
    if (N < 1 || lengths.size() != dirs.size())
    {
        throw std::invalid_argument("FiberSet::addFiber: need N >= 1 "
            "directions and as many lengths");
    }
    x.push_back(x0);
    for (int i = 0; i < N; ++i)
    {
        const Vector3 pi = normalise ? dirs[i].normalized() : dirs[i];
        p.push_back(pi);
        l.push_back(lengths[i]);
        x.push_back(x.back() + lengths[i]*pi);
        v.push_back(Vector3::Zero());
        w.push_back(Vector3::Zero());
        vHist.push_back(Vector3::Zero());
        wHist.push_back(Vector3::Zero());
    }
    hasHistory.push_back(0);
    dtHist.push_back(0);
    material.push_back(m);
    if (fiberId < 0)
    {
        fiberId = nextId;
    }
    id.push_back(fiberId);
    nextId = std::max(nextId, fiberId + 1);
    segOffset.push_back(segOffset.back() + N);
    return nFibers() - 1;
}


int FiberSet::addStraightFiber
(
    const Vector3& x0,
    const Vector3& dir,
    double L,
    int nSeg,
    const FiberMaterial& m,
    long fiberId
)
{
    return addFiber
    (
        x0,
        std::vector<Vector3>(nSeg, dir),
        std::vector<double>(nSeg, L/nSeg),
        m,
        fiberId
    );
}


int FiberSet::maxSegments() const
{
    int n = 0;
    for (int f = 0; f < nFibers(); ++f)
    {
        n = std::max(n, nSegments(f));
    }
    return n;
}


double FiberSet::contourLength(int f) const
{
    double L = 0;
    for (int k = segBegin(f); k < segBegin(f + 1); ++k)
    {
        L += l[k];
    }
    return L;
}


double FiberSet::hingeAngle(int f, int h) const
{
    const int k = segBegin(f) + h;
    return std::atan2(p[k - 1].cross(p[k]).norm(), p[k - 1].dot(p[k]));
}


Segment FiberSet::segment(int f, int k) const
{
    return Segment{x[k + f], p[k], l[k], 0.5*material[f].d};
}


void FiberSet::toSegments(std::vector<Segment>& out) const
{
    out.clear();
    out.reserve(nSegments());
    for (int f = 0; f < nFibers(); ++f)
    {
        for (int k = segBegin(f); k < segBegin(f + 1); ++k)
        {
            out.push_back(segment(f, k));
        }
    }
}


int FiberSet::fiberOf(int k) const
{
    return int(std::upper_bound(segOffset.begin(), segOffset.end(), k)
        - segOffset.begin()) - 1;
}


void FiberSet::rebuildHinges(int f)
{
    const int h0 = hingeBegin(f);
    const int k0 = segBegin(f);
    const int N = nSegments(f);
    for (int i = 0; i < N; ++i)
    {
        x[h0 + i + 1] = x[h0 + i] + l[k0 + i]*p[k0 + i];
    }
}


int FiberSet::splitFiber(int f, int h)
{
    const int N = nSegments(f);
    if (h < 1 || h >= N)
    {
        throw std::out_of_range("FiberSet::splitFiber: hinge not interior");
    }
    // Duplicate hinge h: it ends the first piece and starts the second.
    // The hinge array of later fibers shifts by one, which is exactly the
    // "+ f" in hingeBegin(f) for the new fiber count.
    const int hg = hingeBegin(f) + h;
    const Vector3 xh = x[hg];
    x.insert(x.begin() + hg + 1, xh);

    segOffset.insert(segOffset.begin() + f + 1, segOffset[f] + h);
    material.insert(material.begin() + f + 1, material[f]);
    hasHistory[f] = 0;
    hasHistory.insert(hasHistory.begin() + f + 1, char(0));
    dtHist[f] = 0;
    dtHist.insert(dtHist.begin() + f + 1, 0.0);
    id[f] = nextId++;
    id.insert(id.begin() + f + 1, nextId++);
    return f + 1;
}


void FiberSet::unwrapPeriodic(int f, const Vector3& box)
{
    const int h0 = hingeBegin(f);
    const int N = nSegments(f);
    for (int i = 1; i <= N; ++i)
    {
        for (int c = 0; c < 3; ++c)
        {
            if (box[c] > 0)
            {
                const double dx = x[h0 + i][c] - x[h0 + i - 1][c];
                x[h0 + i][c] -= box[c]*std::round(dx/box[c]);
            }
        }
    }
}

} // End namespace fiberCore
