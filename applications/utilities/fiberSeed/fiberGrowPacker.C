/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberGrowPacker.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The most cells of the grid
constexpr double maxCells = 4e6;

// The axis of fiber f as a segment of radius a
inline fiberCore::Segment axis
(
    const fiberCore::Vector3& c,
    const fiberCore::Vector3& p,
    const double L,
    const double a
)
{
    return fiberCore::Segment{c - 0.5*L*p, p, L, a};
}

// p rotated by the rotation vector w (Rodrigues), renormalised
inline fiberCore::Vector3 rotated
(
    const fiberCore::Vector3& p,
    const fiberCore::Vector3& w
)
{
    const double angle = w.norm();
    if (angle < 1e-300)
    {
        return p;
    }
    const fiberCore::Vector3 k(w/angle);
    const double cs = std::cos(angle);
    const double sn = std::sin(angle);
    fiberCore::Vector3 q(p*cs + k.cross(p)*sn + k*(k.dot(p))*(1 - cs));
    return q/q.norm();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberGrowPacker::fiberGrowPacker
(
    const std::vector<double>& L,
    const std::vector<double>& a,
    const Vector3& lo,
    const Vector3& hi
)
:
    c(L.size(), Vector3::Zero()),
    p(L.size(), Vector3::UnitX()),
    L_(L),
    a_(a),
    aMax_(0),
    lo_(lo),
    hi_(hi)
{
    for (const double ai : a_)
    {
        aMax_ = std::max(aMax_, ai);
    }
    // Pieces of length <= 2 d_max along each axis
    const double lPiece = 4*aMax_;
    for (size_t f = 0; f < L_.size(); ++f)
    {
        const int m = std::max(1, int(std::ceil(L_[f]/lPiece - 1e-9)));
        const double l = L_[f]/m;
        for (int k = 0; k < m; ++k)
        {
            pieceFiber_.push_back(int(f));
            pieceOffset_.push_back((k + 0.5)*l - 0.5*L_[f]);
            pieceHalf_.push_back(0.5*l);
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void fiberGrowPacker::build(const double s, const double skinLength)
{
    const double lPiece = 4*aMax_;
    const double contactMax = 2*aMax_*s*1.01 + skinLength;

    // Grid of edge >= lPiece + contactMax over the bounds (centres can
    // be anywhere in them; pieces are clamped to the outer cells)
    const Vector3 span(hi_ - lo_);
    double h = lPiece + contactMax;
    const double vol = span.x()*span.y()*span.z();
    if (vol/(h*h*h) > maxCells)
    {
        h = std::cbrt(vol/maxCells);
    }
    int nc[3];
    double hc[3];
    for (int i = 0; i < 3; ++i)
    {
        if (periodic_[i])
        {
            // Whole cells over the period (class description)
            if (span[i] < 2*h)
            {
                throw std::runtime_error
                (
                    "packing grow: a periodic extent is shorter than twice"
                    " the pair grid's edge"
                );
            }
            nc[i] = std::max(1, int(std::floor(span[i]/h)));
            hc[i] = span[i]/nc[i];
        }
        else
        {
            nc[i] = std::max(1, int(std::ceil(span[i]/h)));
            hc[i] = h;
        }
    }
    const auto cellOf = [&](const Vector3& x)
    {
        int ijk[3];
        for (int i = 0; i < 3; ++i)
        {
            int k = int(std::floor((x[i] - lo_[i])/hc[i]));
            if (periodic_[i])
            {
                k = ((k % nc[i]) + nc[i]) % nc[i];
            }
            ijk[i] = std::min(std::max(k, 0), nc[i] - 1);
        }
        return (ijk[0]*nc[1] + ijk[1])*nc[2] + ijk[2];
    };
    // The stencil's cells along axis d around m (wrapped, each once)
    const auto stencil = [&](const int d, const int m, int out[3])
    {
        int n = 0;
        for (int o = -1; o <= 1; ++o)
        {
            int k = m + o;
            if (periodic_[d])
            {
                k = ((k % nc[d]) + nc[d]) % nc[d];
            }
            else if (k < 0 || k >= nc[d])
            {
                continue;
            }
            bool seen = false;
            for (int q = 0; q < n; ++q)
            {
                seen = seen || out[q] == k;
            }
            if (!seen)
            {
                out[n++] = k;
            }
        }
        return n;
    };

    // The pieces: centre, half length, fiber
    struct piece
    {
        Vector3 x;
        double half;
        int fiber;
        int cell;
    };
    std::vector<piece> pieces(pieceFiber_.size());
    for (size_t o = 0; o < pieces.size(); ++o)
    {
        const int f = pieceFiber_[o];
        const Vector3 x(c[f] + pieceOffset_[o]*p[f]);
        pieces[o] = {x, pieceHalf_[o], f, cellOf(x)};
    }

    // Counting sort by cell
    const size_t nCells = size_t(nc[0])*nc[1]*nc[2];
    std::vector<int> start(nCells + 1, 0);
    for (const piece& q : pieces)
    {
        ++start[q.cell + 1];
    }
    for (size_t i = 0; i < nCells; ++i)
    {
        start[i + 1] += start[i];
    }
    std::vector<int> sorted(pieces.size());
    {
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (size_t o = 0; o < pieces.size(); ++o)
        {
            sorted[fill[pieces[o].cell]++] = int(o);
        }
    }

    // Piece pairs of different fibers by centre distance, then by the
    // exact axis distance of the pieces
    pairs_.clear();
    for (size_t oq = 0; oq < pieces.size(); ++oq)
    {
        const piece& q = pieces[oq];
        const int cq = q.cell;
        const int iq = cq/(nc[1]*nc[2]);
        const int jq = (cq/nc[2]) % nc[1];
        const int kq = cq % nc[2];
        int si[3], sj[3], sk[3];
        const int ni = stencil(0, iq, si);
        const int nj = stencil(1, jq, sj);
        const int nk = stencil(2, kq, sk);
        for (int ii = 0; ii < ni; ++ii)
        {
            for (int jj = 0; jj < nj; ++jj)
            {
                for (int kk = 0; kk < nk; ++kk)
                {
                    const int cell = (si[ii]*nc[1] + sj[jj])*nc[2] + sk[kk];
                    for (int o = start[cell]; o < start[cell + 1]; ++o)
                    {
                        const int orr = sorted[o];
                        const piece& r = pieces[orr];
                        if (r.fiber <= q.fiber)
                        {
                            continue;
                        }
                        const double cut =
                            s*1.01*(a_[q.fiber] + a_[r.fiber]) + skinLength;
                        const double reach = q.half + r.half + cut;
                        const Vector3 sh(imageShift(q.x, r.x));
                        if ((q.x - r.x - sh).squaredNorm() >= reach*reach)
                        {
                            continue;
                        }
                        fiberCore::Segment B(pieceAxis(orr));
                        B.x0 += sh;
                        const fiberCore::ClosestPoints cp =
                            fiberCore::closestPoints(pieceAxis(int(oq)), B);
                        if (cp.G.squaredNorm() < cut*cut)
                        {
                            pairs_.emplace_back(int(oq), orr);
                        }
                    }
                }
            }
        }
    }
    // A fixed order (the grid visits are fixed already)
    std::sort(pairs_.begin(), pairs_.end());

    cBuild_ = c;
    pBuild_ = p;
    sBuild_ = s;
}


double fiberGrowPacker::forces
(
    const double s,
    const double inflate,
    std::vector<Vector3>& F,
    std::vector<Vector3>& T,
    double& maxOverlap
) const
{
    const size_t n = L_.size();
    F.assign(n, Vector3::Zero());
    T.assign(n, Vector3::Zero());
    maxOverlap = 0;
    double E = 0;
    for (const auto& ij : pairs_)
    {
        const int i = pieceFiber_[ij.first];
        const int j = pieceFiber_[ij.second];
        const double sigma = inflate*s*(a_[i] + a_[j]);
        const fiberCore::Segment A(pieceAxis(ij.first));
        fiberCore::Segment B(pieceAxis(ij.second));
        // (periodic: the image of B nearest to A, by the piece centres)
        const Vector3 sh(imageShift(A.centre(), B.centre()));
        B.x0 += sh;
        const fiberCore::ClosestPoints cp = fiberCore::closestPoints(A, B);
        const double r2 = cp.G.squaredNorm();
        if (r2 >= sigma*sigma)
        {
            continue;
        }
        const double r = std::sqrt(r2);
        const double delta = sigma - r;
        // n from j towards i; crossing axes: along p_i ^ p_j
        Vector3 nij;
        if (r > 1e-12*sigma)
        {
            nij = -cp.G/r;
        }
        else
        {
            nij = p[i].cross(p[j]);
            if (nij.norm() < 1e-12)
            {
                nij = p[i].unitOrthogonal();
            }
            nij.normalize();
        }
        const Vector3 f(delta*nij);
        F[i] += f;
        F[j] -= f;
        T[i] += (A.at(cp.sA) - c[i]).cross(f);
        T[j] -= (B.at(cp.sB) - sh - c[j]).cross(f);
        E += 0.5*delta*delta;
        maxOverlap = std::max(maxOverlap, delta/sigma);
    }
    return E;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fiberGrowPacker::result fiberGrowPacker::run
(
    const settings& set,
    const constraint& constrain,
    const support& allowed,
    const wall& walls,
    const logger& log
)
{
    const int n = int(L_.size());
    const double skinLength = set.skin*2*aMax_;
    const double stepMax = set.maxStep*2*aMax_*set.inflate;

    std::vector<double> inertia(n);
    for (int f = 0; f < n; ++f)
    {
        inertia[f] = L_[f]*L_[f]/12 + 0.1*a_[f]*a_[f];
    }

    // FIRE (Bitzek et al. 2006, Phys. Rev. Lett. 97, 170201)
    const int nMin = 5;
    const double fInc = 1.1;
    const double fDec = 0.5;
    const double alpha0 = 0.1;
    const double fAlpha = 0.99;
    double dt = set.dt0;
    double alpha = alpha0;
    int nPositive = 0;

    std::vector<Vector3> v(n, Vector3::Zero());
    std::vector<Vector3> w(n, Vector3::Zero());
    std::vector<Vector3> F, T;

    double s = set.s0;
    double g = set.g0;
    long sweepsThisStep = 0;
    result res;

    build(s, skinLength);
    ++res.builds;

    while (true)
    {
        // Rebuild when a pair outside the list could have come within
        // sigma: the two fibers moved by at most 2 maxDisp, sigma grew
        double maxDisp = 0;
        for (int f = 0; f < n; ++f)
        {
            const double d =
                (c[f] - cBuild_[f]).norm() + 0.5*L_[f]*(p[f] - pBuild_[f]).norm();
            maxDisp = std::max(maxDisp, d);
        }
        if
        (
            2*maxDisp
          + std::max(0.0, set.inflate*s - 1.01*sBuild_)*2*aMax_
          > skinLength
        )
        {
            build(s, skinLength);
            ++res.builds;
        }

        double maxOverlap = 0;
        res.energy = forces(s, set.inflate, F, T, maxOverlap);
        if (walls)
        {
            for (int f = 0; f < n; ++f)
            {
                maxOverlap = std::max
                (
                    maxOverlap,
                    walls(f, c[f], p[f], set.inflate, F[f], T[f])
                );
            }
        }
        res.maxOverlap = maxOverlap;
        for (int f = 0; f < n; ++f)
        {
            T[f] = allowed(p[f], T[f]);
        }

        if (set.logEvery > 0 && res.sweeps % set.logEvery == 0)
        {
            log(res, s, g, pairs_.size());
        }

        // Converged at this size: grow, or done
        const bool last = (s >= 1);
        if (maxOverlap < (last ? set.finalTol : set.growTol))
        {
            res.sReached = s;
            if (last)
            {
                res.done = true;
                break;
            }
            if (res.steps > 0)
            {
                if (sweepsThisStep > set.slowSweeps)
                {
                    g *= 0.5;
                }
                else if (sweepsThisStep < set.fastSweeps)
                {
                    g = std::min(1.5*g, set.gMax);
                }
            }
            if (g < set.gMin)
            {
                break;
            }
            s = std::min(1.0, s*(1 + g));
            ++res.steps;
            sweepsThisStep = 0;
            continue;
        }

        if (res.sweeps >= set.maxSweeps)
        {
            break;
        }
        ++res.sweeps;
        ++sweepsThisStep;

        // FIRE: power and mixing in the coordinates (x, sqrt(I) theta)
        double P = 0, vv = 0, ff = 0;
        for (int f = 0; f < n; ++f)
        {
            P += F[f].dot(v[f]) + T[f].dot(w[f]);
            vv += v[f].squaredNorm() + inertia[f]*w[f].squaredNorm();
            ff += F[f].squaredNorm() + T[f].squaredNorm()/inertia[f];
        }
        // (P = 0: at rest after a reset, not a step uphill)
        if (P >= 0)
        {
            const double mix = (ff > 0) ? alpha*std::sqrt(vv/ff) : 0;
            for (int f = 0; f < n; ++f)
            {
                v[f] = (1 - alpha)*v[f] + mix*F[f];
                w[f] = (1 - alpha)*w[f] + mix*T[f]/inertia[f];
            }
            if (++nPositive > nMin)
            {
                dt = std::min(dt*fInc, set.dtMax);
                alpha *= fAlpha;
            }
        }
        else
        {
            nPositive = 0;
            dt = std::max(dt*fDec, set.dtMin);
            alpha = alpha0;
            for (int f = 0; f < n; ++f)
            {
                v[f].setZero();
                w[f].setZero();
            }
        }

        // Semi-implicit Euler, moves limited, then the constraint
        res.dt = dt;
        res.nConstrained = 0;
        for (int f = 0; f < n; ++f)
        {
            v[f] += dt*F[f];
            w[f] = allowed(p[f], w[f] + dt*T[f]/inertia[f]);
            Vector3 dx(dt*v[f]);
            Vector3 dtheta(dt*w[f]);
            const double move = std::max(dx.norm(), 0.5*L_[f]*dtheta.norm());
            if (move > stepMax)
            {
                dx *= stepMax/move;
                dtheta *= stepMax/move;
            }
            Vector3 cNew(c[f] + dx);
            Vector3 pNew(rotated(p[f], dtheta));
            if (constrain(f, cNew, pNew, c[f], p[f]))
            {
                v[f].setZero();
                w[f].setZero();
                ++res.nConstrained;
            }
            c[f] = cNew;
            p[f] = pNew;
        }
    }

    if (set.logEvery > 0)
    {
        log(res, s, g, pairs_.size());
    }
    return res;
}


// ************************************************************************* //
