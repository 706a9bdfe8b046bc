/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberTimeStepControl.H"
#include "MinMax.H"
#include <algorithm>
#include <cmath>
#include <cstring>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

namespace
{
    // A limit of adjustTimeStepCoeffs (optional, > 0)
    Foam::scalar stepLimit
    (
        const Foam::dictionary& cloudDict,
        const char* key,
        const Foam::scalar deflt
    )
    {
        return cloudDict.subOrEmptyDict("adjustTimeStepCoeffs")
            .getCheckOrDefault<Foam::scalar>
            (
                key, deflt, Foam::scalarMinMax(Foam::VSMALL, Foam::GREAT)
            );
    }
}


Foam::fiberTimeStepControl::fiberTimeStepControl(const dictionary& cloudDict)
:
    active_(false),
    contacts_(false),
    maxStrain_(stepLimit(cloudDict, "maxStrain", 0.01)),
    maxRotation_(stepLimit(cloudDict, "maxRotation", 0.005)),
    maxHingeChange_(stepLimit(cloudDict, "maxHingeAngleChange", 0.005)),
    maxDisplacement_(stepLimit(cloudDict, "maxDisplacement", 0.1)),
    maxContactLoad_(stepLimit(cloudDict, "maxContactLoad", 0.5)),
    rate_(0),
    rotation_(0),
    hingeChange_(0),
    displacement_(0),
    contactLoad_(0),
    nStamps_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fiberTimeStepControl::cached
(
    const fiberCore::FiberSet& all,
    const int k0,
    const int N
) const
{
    // One stamp over the range: one afterFiber call wrote all of it (its
    // fiber held these segments in this order); the same directions to
    // the bit: the same angles
    if (N < 2 || k0 + N > int(stamp_.size()) || stamp_[k0] == 0)
    {
        return false;
    }
    for (int i = 1; i < N; ++i)
    {
        if (stamp_[k0 + i] != stamp_[k0])
        {
            return false;
        }
    }
    return std::memcmp
    (
        pCache_[k0].data(), all.p[k0].data(), N*sizeof(fiberCore::Vector3)
    ) == 0;
}


void Foam::fiberTimeStepControl::beforeFiber
(
    const fiberCore::FiberSet& all,
    const int f
)
{
    const int N = all.nSegments(f);
    const int k0 = all.segBegin(f);
    const int h0 = all.hingeBegin(f);
    pOld_.assign(all.p.begin() + k0, all.p.begin() + k0 + N);
    if (contacts_)
    {
        cOld_.resize(N);
        for (int i = 0; i < N; ++i)
        {
            cOld_[i] = 0.5*(all.x[h0 + i] + all.x[h0 + i + 1]);
        }
    }
    thetaOld_.resize(std::max(N - 1, 0));
    const bool hit = cached(all, k0, N);
    for (int j = 1; j < N; ++j)
    {
        thetaOld_[j - 1] = hit ? thetaCache_[k0 + j] : all.hingeAngle(f, j);
    }
}


void Foam::fiberTimeStepControl::afterFiber
(
    const fiberCore::FiberSet& all,
    const int f
)
{
    const int N = all.nSegments(f);
    const int k0 = all.segBegin(f);
    const int h0 = all.hingeBegin(f);

    // The largest angle between a segment's old and new direction,
    // atan2(|p0 x p|, p0.p) (accurate when small), taken of the largest
    // only: (c, s) = (|p0 x p|, p0.p) of two segments are ordered by the
    // sign of c s_b - s c_b (sin of the angle between them). Where that is
    // within 1e-12 of the scale, angles closer than about 1e-12 rad, far
    // more than atan2's rounding, both atan2 are compared: the maximum is
    // the one of every segment's atan2 to the bit
    double cb = 0, sb = 1, best = 0;
    bool known = true;
    for (int i = 0; i < N; ++i)
    {
        const double c = pOld_[i].cross(all.p[k0 + i]).norm();
        const double s = pOld_[i].dot(all.p[k0 + i]);
        const double ahead = c*sb - s*cb;
        const double tol =
            1e-12*(std::abs(c) + std::abs(s))*(std::abs(cb) + std::abs(sb));
        if (ahead > tol)
        {
            cb = c;
            sb = s;
            known = false;
        }
        else if (ahead >= -tol)
        {
            if (!known)
            {
                best = std::atan2(cb, sb);
                known = true;
            }
            const double t = std::atan2(c, s);
            if (t > best)
            {
                best = t;
                cb = c;
                sb = s;
            }
        }
    }
    rotation_ = max(rotation_, known ? best : std::atan2(cb, sb));

    if (contacts_)
    {
        const double d = all.material[f].d;
        for (int i = 0; i < N; ++i)
        {
            const fiberCore::Vector3 ci =
                0.5*(all.x[h0 + i] + all.x[h0 + i + 1]);
            displacement_ = max(displacement_, (ci - cOld_[i]).norm()/d);
        }
    }

    // The new angles are the next step's old ones (cached())
    if (int(stamp_.size()) < all.nSegments())
    {
        pCache_.resize(all.nSegments());
        thetaCache_.resize(all.nSegments());
        stamp_.resize(all.nSegments(), 0);
    }
    for (int j = 1; j < N; ++j)
    {
        const double theta = all.hingeAngle(f, j);
        hingeChange_ = max(hingeChange_, std::abs(theta - thetaOld_[j - 1]));
        thetaCache_[k0 + j] = theta;
    }
    std::copy
    (
        all.p.begin() + k0, all.p.begin() + k0 + N, pCache_.begin() + k0
    );
    std::fill(stamp_.begin() + k0, stamp_.begin() + k0 + N, ++nStamps_);
}


void Foam::fiberTimeStepControl::flowRate
(
    const std::vector<fiberCore::FlowSample>& s
)
{
    // The largest squares, one sqrt each: sqrt is correctly rounded, so
    // monotonic, and the result is the largest of the per-sample norms to
    // the bit (Eigen's norm() is sqrt(squaredNorm()))
    double omega2 = 0, strain2 = 0;
    for (const fiberCore::FlowSample& q : s)
    {
        omega2 = max(omega2, q.Omega.squaredNorm());
        if (q.hasGradU)
        {
            const fiberCore::Matrix3 D = 0.5*(q.gradU + q.gradU.transpose());
            strain2 = max(strain2, 2*D.squaredNorm());
        }
    }
    rate_ = max(rate_, 2*std::sqrt(omega2));
    rate_ = max(rate_, std::sqrt(strain2));
}


void Foam::fiberTimeStepControl::contactLoad
(
    const scalar fN,
    const scalar bound
)
{
    if (bound > 0)
    {
        contactLoad_ = max(contactLoad_, fN/bound);
    }
}


Foam::scalar Foam::fiberTimeStepControl::nextDeltaT
(
    const scalar dt,
    const scalar dtMax
)
{
    // f = limit/measured of each measure; the smallest sets the step
    const scalar tiny = VSMALL;
    scalar fact = maxStrain_/max(rate_*dt, tiny);
    fact = min(fact, maxRotation_/max(rotation_, tiny));
    fact = min(fact, maxHingeChange_/max(hingeChange_, tiny));
    if (contacts_)
    {
        fact = min(fact, maxDisplacement_/max(displacement_, tiny));
        fact = min(fact, maxContactLoad_/max(contactLoad_, tiny));
    }
    // OpenFOAM's damping (setDeltaT.H): grow slowly, shrink at once
    const scalar change = min(min(fact, 1 + 0.1*fact), 1.2);
    rate_ = rotation_ = hingeChange_ = displacement_ = contactLoad_ = 0;
    return min(change*dt, dtMax);
}


// ************************************************************************* //
