/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberTimeStepControl.H"
#include "MinMax.H"
#include <algorithm>
#include <cmath>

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
    contactLoad_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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
    cOld_.resize(N);
    for (int i = 0; i < N; ++i)
    {
        cOld_[i] = 0.5*(all.x[h0 + i] + all.x[h0 + i + 1]);
    }
    thetaOld_.resize(std::max(N - 1, 0));
    for (int j = 1; j < N; ++j)
    {
        thetaOld_[j - 1] = all.hingeAngle(f, j);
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
    const double d = all.material[f].d;
    for (int i = 0; i < N; ++i)
    {
        // The angle between the old and new direction, accurate when small
        const double c = pOld_[i].cross(all.p[k0 + i]).norm();
        const double s = pOld_[i].dot(all.p[k0 + i]);
        rotation_ = max(rotation_, std::atan2(c, s));
        const fiberCore::Vector3 ci =
            0.5*(all.x[h0 + i] + all.x[h0 + i + 1]);
        displacement_ = max(displacement_, (ci - cOld_[i]).norm()/d);
    }
    for (int j = 1; j < N; ++j)
    {
        hingeChange_ = max
        (
            hingeChange_, std::abs(all.hingeAngle(f, j) - thetaOld_[j - 1])
        );
    }
}


void Foam::fiberTimeStepControl::flowRate
(
    const std::vector<fiberCore::FlowSample>& s
)
{
    for (const fiberCore::FlowSample& q : s)
    {
        rate_ = max(rate_, 2*q.Omega.norm());
        if (q.hasGradU)
        {
            const fiberCore::Matrix3 D = 0.5*(q.gradU + q.gradU.transpose());
            rate_ = max(rate_, std::sqrt(2*D.squaredNorm()));
        }
    }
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
