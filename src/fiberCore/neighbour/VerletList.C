/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "neighbour/VerletList.H"
#include "geometry/ClosestPoints.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

fiberCore::VerletList::VerletList
(
    double cutoff,
    double skin,
    const PeriodicBox& box,
    int nExcluded
)
:
    cutoff_(cutoff),
    skin_(skin),
    nextSkin_(skin),
    box_(box),
    cells_(cutoff + skin, box, nExcluded)
{
    if (!(cutoff > 0.0) || !(skin > 0.0))
    {
        throw std::invalid_argument("VerletList: cutoff and skin must be > 0");
    }
}


void fiberCore::VerletList::setSkin(double skin)
{
    if (!(skin > 0.0))
    {
        throw std::invalid_argument("VerletList: skin must be > 0");
    }
    nextSkin_ = skin;
}


void fiberCore::VerletList::setLinearFlow(const LinearFlow& flow)
{
    const Matrix3& G = flow.G;
    for (int a = 0; a < 3; ++a)
    {
        if (box_.periodic[a] && G.col(a).squaredNorm() > 0.0)
        {
            throw std::invalid_argument
            (
                "VerletList: the affine velocity gradient must not vary the"
                " velocity along a periodic axis (its images would shear)"
            );
        }
    }
    if (!G.allFinite() || !flow.u0.allFinite())
    {
        throw std::invalid_argument("VerletList: non-finite linear flow");
    }
    nextFlow_ = flow;
}


fiberCore::VerletList::LinearFlow fiberCore::VerletList::fitLinearFlow
(
    const std::vector<Segment>& segments,
    const std::vector<Vector3>& v,
    const PeriodicBox& box
)
{
    LinearFlow fit;
    const std::size_t N = std::min(segments.size(), v.size());
    if (N == 0)
    {
        return fit;
    }
    Vector3 xm = Vector3::Zero();
    Vector3 vm = Vector3::Zero();
    for (std::size_t k = 0; k < N; ++k)
    {
        xm += segments[k].x0;
        vm += v[k];
    }
    xm /= double(N);
    vm /= double(N);
    // Normal equations G C = B on the centred positions
    Matrix3 C = Matrix3::Zero();
    Matrix3 B = Matrix3::Zero();
    for (std::size_t k = 0; k < N; ++k)
    {
        const Vector3 dx = segments[k].x0 - xm;
        C += dx*dx.transpose();
        B += (v[k] - vm)*dx.transpose();
    }
    const double scale = C.trace();
    std::array<bool, 3> use = {{false, false, false}};
    for (int a = 0; a < 3; ++a)
    {
        use[a] = !box.periodic[a] && scale > 0.0 && C(a, a) > 1e-12*scale;
    }
    for (int a = 0; a < 3; ++a)
    {
        for (int b = 0; b < 3; ++b)
        {
            if (!use[a] || !use[b])
            {
                C(a, b) = a == b ? 1.0 : 0.0;
            }
        }
        if (!use[a])
        {
            B.col(a).setZero();
        }
    }
    fit.G = C.ldlt().solve(B.transpose()).transpose();
    for (int a = 0; a < 3; ++a)
    {
        if (!use[a])
        {
            fit.G.col(a).setZero();
        }
    }
    if (!fit.G.allFinite())
    {
        fit.G.setZero();
    }
    fit.u0 = vm - fit.G*xm;
    return fit;
}


double fiberCore::VerletList::sigmaMinBound(const Matrix3& E)
{
    // |F d|^2 = |d|^2 + d^T M d >= (1 + lambda_min(M)) |d|^2, and
    // lambda_min(M) >= min_i (M_ii - sum_{j != i} |M_ij|) (Gershgorin);
    // the margin covers the rounding of M (a few ulps of its entries)
    const Matrix3 M = E + E.transpose() + E.transpose()*E;
    double g = HUGE_VAL;
    for (int i = 0; i < 3; ++i)
    {
        double off = 0.0;
        for (int j = 0; j < 3; ++j)
        {
            off += j == i ? 0.0 : std::abs(M(i, j));
        }
        g = std::min(g, M(i, i) - off);
    }
    g -= 1e-12*(1.0 + M.cwiseAbs().sum());
    return 1.0 + g > 0.0 ? std::sqrt(1.0 + g) : 0.0;
}


double fiberCore::VerletList::optimalSkin
(
    double cutoff,
    double l,
    double displacementPerStep,
    double beta,
    double sMin,
    double sMax
)
{
    const double pi = 3.14159265358979323846;
    auto V = [&](double r)
    {
        return (4.0*pi/3.0)*r*r*r + 2.0*pi*l*r*r + 0.5*pi*l*l*r;
    };
    auto dV = [&](double r)
    {
        return 4.0*pi*r*r + 4.0*pi*l*r + 0.5*pi*l*l;
    };
    const double rhs = 2.0*beta*std::max(0.0, displacementPerStep)*V(cutoff);
    const double lo = std::min(sMin, sMax);
    // s^2 V'(c + s) increases with s: bisection on [0, sMax]
    if (sMax*sMax*dV(cutoff + sMax) <= rhs)
    {
        return sMax;
    }
    double a = 0.0;
    double b = sMax;
    for (int it = 0; it < 60; ++it)
    {
        const double m = 0.5*(a + b);
        (m*m*dV(cutoff + m) < rhs ? a : b) = m;
    }
    return std::max(0.5*(a + b), lo);
}


double fiberCore::VerletList::largestSkin
(
    double cutoff,
    double lMax,
    const PeriodicBox& box
)
{
    double s = HUGE_VAL;
    for (int d = 0; d < 3; ++d)
    {
        if (box.periodic[d])
        {
            s = std::min(s, 0.5*box.length[d]/1.01 - lMax - cutoff);
        }
    }
    return s;
}


bool fiberCore::VerletList::unwrap(const std::vector<Segment>& segments)
{
    const std::size_t N = segments.size();
    // The affine map of the build positions (x -> x + u0 t + E x, E =
    // G t); with E = 0 the limit is the plain test's, 2 delta <= skin
    const Matrix3 E = flow_.G*elapsed_;
    const Vector3 T = flow_.u0*elapsed_;
    const bool affine = E.squaredNorm() > 0.0 || T.squaredNorm() > 0.0;
    double limit = 0.5*skin_;
    double sigma = 1.0;
    if (E.squaredNorm() > 0.0)
    {
        sigma = sigmaMinBound(E);
        limit = 0.5*(sigma*(cutoff_ + skin_) - cutoff_);
        if (!(limit > 0.0))
        {
            return false;
        }
    }
    double delta2 = 0.0;
    const double limit2 = limit*limit;
    const double plain2 = 0.25*skin_*skin_;
    bool plainValid = true;
    const bool periodic = unwrapImages_
     && (box_.periodic[0] || box_.periodic[1] || box_.periodic[2]);
    if (periodic)
    {
        wrap_.assign(N, std::array<int, 3>{{0, 0, 0}});
    }
    long nWrapped = 0;
    for (std::size_t k = 0; k < N; ++k)
    {
        Vector3 d0 = segments[k].x0 - ref0_[k];
        Vector3 d1 = segments[k].end() - ref1_[k];
        Vector3 a0 = Vector3::Zero();
        Vector3 a1 = Vector3::Zero();
        if (affine)
        {
            // Non-affine part first, so the wraps are found on it (E has
            // zero periodic columns: E (ref + n L) = E ref)
            a0 = T + E*ref0_[k];
            a1 = T + E*ref1_[k];
            d0 -= a0;
            d1 -= a1;
        }
        if (periodic)
        {
            // Whole box lengths are a wrap, not a motion (exact below L/2)
            bool wrapped = false;
            for (int a = 0; a < 3; ++a)
            {
                if (box_.periodic[a])
                {
                    const long n = std::lround(d0[a]/box_.length[a]);
                    if (n != 0)
                    {
                        const double D = static_cast<double>(n)*box_.length[a];
                        d0[a] -= D;
                        d1[a] -= D;
                        wrap_[k][a] = static_cast<int>(n);
                        wrapped = true;
                    }
                }
            }
            nWrapped += wrapped;
        }
        if (affine)
        {
            plainValid = plainValid
             && (d0 + a0).squaredNorm() <= plain2
             && (d1 + a1).squaredNorm() <= plain2;
        }
        const double e2 = std::max(d0.squaredNorm(), d1.squaredNorm());
        if (e2 > limit2)
        {
            return false;
        }
        delta2 = std::max(delta2, e2);
    }
    nAffineReuses_ += !plainValid;
    deltaMax_ = std::sqrt(delta2);
    sigma_ = sigma;
    if (nWrapped == 0)
    {
        return true;
    }

    // Move the wrapped references with their segments, and the pairs'
    // images: segment j + shift stays next to segment i
    for (std::size_t k = 0; k < N; ++k)
    {
        const std::array<int, 3>& n = wrap_[k];
        for (int a = 0; a < 3; ++a)
        {
            if (n[a] != 0)
            {
                const double D = static_cast<double>(n[a])*box_.length[a];
                ref0_[k][a] += D;
                ref1_[k][a] += D;
            }
        }
    }
    for (NeighbourPair& pr : listed_)
    {
        const std::array<int, 3>& ni = wrap_[pr.i];
        const std::array<int, 3>& nj = wrap_[pr.j];
        for (int a = 0; a < 3; ++a)
        {
            if (ni[a] != nj[a])
            {
                const long m =
                    std::lround(pr.shift[a]/box_.length[a]) + ni[a] - nj[a];
                pr.shift[a] = box_.length[a]*static_cast<double>(m);
            }
        }
    }
    nWraps_ += nWrapped;
    return true;
}


bool fiberCore::VerletList::update
(
    const std::vector<Segment>& segments,
    const std::vector<SegmentId>& ids
)
{
    const std::size_t N = segments.size();
    bool rebuild = !valid_ || N != ref0_.size() || ids.size() != N;
    for (std::size_t k = 0; k < N && !rebuild; ++k)
    {
        rebuild =
            ids[k].fiber != refIds_[k].fiber
         || ids[k].index != refIds_[k].index;
    }
    if (!rebuild && frozen_)
    {
        // (the test hook's stale list: all of it, whatever the motion)
        pairs_ = listed_;
        return false;
    }
    if (!rebuild && unwrap(segments))
    {
        prune();
        return false;
    }

    skin_ = nextSkin_;
    flow_ = nextFlow_;
    elapsed_ = 0.0;
    cells_.setRange(cutoff_ + skin_);
    // (sorted by (i, j), CellList.H: the contact loads are summed in list
    // order, and a list built at another moment, a restart builds its own,
    // must sum the same pairs in the same order, to the bit)
    cells_.findPairs(segments, ids, listed_, buildDistance_);
    deltaMax_ = 0.0;
    sigma_ = 1.0;
    prune();
    ref0_.resize(N);
    ref1_.resize(N);
    for (std::size_t k = 0; k < N; ++k)
    {
        ref0_[k] = segments[k].x0;
        ref1_[k] = segments[k].end();
    }
    refIds_ = ids;
    valid_ = true;
    ++nBuilds_;
    return true;
}


void fiberCore::VerletList::prune()
{
    // Now at least sigma d_b - 2 deltaMax apart (VerletList.H); 1e-9 of
    // the bound covers the rounding of the distances
    pairs_.clear();
    if (!(sigma_ > 0.0))
    {
        pairs_ = listed_;
        return;
    }
    const double keep = (cutoff_ + 2.0*deltaMax_)*(1.0 + 1e-9)/sigma_;
    for (std::size_t q = 0; q < listed_.size(); ++q)
    {
        if (buildDistance_[q] <= keep)
        {
            pairs_.push_back(listed_[q]);
        }
    }
}


void fiberCore::VerletList::contactPairs
(
    const std::vector<Segment>& segments,
    std::vector<NeighbourPair>& out
) const
{
    out.clear();
    const double cut2 = cutoff_*cutoff_;
    for (const NeighbourPair& pr : pairs_)
    {
        Segment B = segments[pr.j];
        B.x0 += pr.shift;
        if (closestPoints(segments[pr.i], B).G.squaredNorm() < cut2)
        {
            out.push_back(pr);
        }
    }
}
