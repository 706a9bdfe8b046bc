/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "seedOrientation.H"
#include "OStringStream.H"
#include "unitConversion.H"
#include "readChoice.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::seedOrientation::orientationType>
Foam::seedOrientation::orientationTypeNames
({
    { orientationType::random3D, "random3D" },
    { orientationType::randomPlanar, "randomPlanar" },
    { orientationType::aligned, "aligned" },
    { orientationType::histogram, "histogram" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// A unit vector read from dict (FatalIOError for a zero vector)
Foam::vector readUnit(const Foam::dictionary& dict, const Foam::word& key)
{
    using namespace Foam;
    const vector v(dict.get<vector>(key));
    if (mag(v) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword " << key << " is a zero vector" << nl
            << exit(FatalIOError);
    }
    return v/mag(v);
}


// A unit vector normal to n
Foam::vector anyNormal(const Foam::vector& n)
{
    using namespace Foam;
    const vector t = (mag(n.x()) < 0.9) ? vector(1, 0, 0) : vector(0, 1, 0);
    const vector e = t - (t & n)*n;
    return e/mag(e);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seedOrientation::seedOrientation
(
    const dictionary& parent,
    const fileName& casePath
)
:
    type_(orientationType::random3D),
    normal_(0, 0, 1),
    e1_(1, 0, 0),
    e2_(0, 1, 0),
    binWidth_(0)
{
    const dictionary& dict = parent.subDict("orientation");
    type_ = readChoice(orientationTypeNames, dict, "type");

    switch (type_)
    {
        case orientationType::random3D:
        {
            break;
        }
        case orientationType::aligned:
        {
            e1_ = readUnit(dict, "direction");
            break;
        }
        case orientationType::randomPlanar:
        {
            normal_ = readUnit(dict, "normal");
            e1_ = anyNormal(normal_);
            e2_ = normal_ ^ e1_;
            break;
        }
        case orientationType::histogram:
        {
            normal_ = readUnit(dict, "normal");
            const vector d(readUnit(dict, "direction"));
            const vector t(d - (d & normal_)*normal_);
            if (mag(t) < 1e-6)
            {
                FatalIOErrorInFunction(dict)
                    << "direction " << d << " is parallel to normal "
                    << normal_ << nl << exit(FatalIOError);
            }
            e1_ = t/mag(t);
            e2_ = normal_ ^ e1_;

            table_.reset(new seedTable(dict, "file", casePath));
            const scalarList& phi = table_->values();
            binWidth_ = (phi.size() > 1) ? phi[1] - phi[0] : 180;
            for (label i = 1; i < phi.size(); ++i)
            {
                if
                (
                    !(binWidth_ > 0)
                 || mag(phi[i] - phi[i - 1] - binWidth_) > 1e-6*binWidth_
                )
                {
                    FatalIOErrorInFunction(dict)
                        << table_->file() << ": the bin centres must rise"
                        << " in equal steps; row " << i + 1 << " does not"
                        << nl << exit(FatalIOError);
                }
            }
            binWidth_ = degToRad(binWidth_);
            break;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::seedOrientation::sample(seedRandom& rng) const
{
    switch (type_)
    {
        case orientationType::random3D:
        {
            return rng.unitVector();
        }
        case orientationType::aligned:
        {
            return e1_;
        }
        case orientationType::randomPlanar:
        {
            const scalar phi = constant::mathematical::twoPi*rng.sample01();
            return std::cos(phi)*e1_ + std::sin(phi)*e2_;
        }
        case orientationType::histogram:
        {
            const label i = table_->sampleIndex(rng);
            const scalar phi =
                degToRad(table_->values()[i])
              + binWidth_*(rng.sample01() - 0.5);
            return std::cos(phi)*e1_ + std::sin(phi)*e2_;
        }
    }
    return e1_;
}


Foam::vector Foam::seedOrientation::perturb
(
    const vector& p,
    const scalar sigma,
    seedRandom& rng
) const
{
    switch (type_)
    {
        case orientationType::random3D:
        {
            // The density of p' depends only on the angle (p, p'): symmetric
            const vector q(p + sigma*rng.normalVector());
            const scalar m = mag(q);
            return (m > VSMALL) ? q/m : p;
        }
        case orientationType::randomPlanar:
        {
            const scalar t = sigma*rng.normal();
            const vector q((p & e1_)*e1_ + (p & e2_)*e2_);
            return std::cos(t)*q + std::sin(t)*(normal_ ^ q);
        }
        case orientationType::aligned:
        case orientationType::histogram:
        {
            break;
        }
    }
    return p;
}


Foam::vector Foam::seedOrientation::rotate
(
    const vector& p,
    const vector& theta
) const
{
    switch (type_)
    {
        case orientationType::random3D:
        {
            const vector q(p + (theta ^ p));
            return q/mag(q);
        }
        case orientationType::randomPlanar:
        {
            const scalar t = theta & normal_;
            const vector q((p & e1_)*e1_ + (p & e2_)*e2_);
            return std::cos(t)*q + std::sin(t)*(normal_ ^ q);
        }
        case orientationType::aligned:
        case orientationType::histogram:
        {
            break;
        }
    }
    return p;
}


Foam::string Foam::seedOrientation::describe() const
{
    OStringStream os;
    os  << "orientation: " << orientationTypeNames[type_];
    switch (type_)
    {
        case orientationType::random3D:
            break;
        case orientationType::aligned:
            os  << " direction " << e1_;
            break;
        case orientationType::randomPlanar:
            os  << " normal " << normal_;
            break;
        case orientationType::histogram:
            os  << " normal " << normal_ << " phi = 0 along " << e1_ << ", "
                << table_->values().size() << " bins of "
                << radToDeg(binWidth_) << " deg from " << table_->file();
            break;
    }
    return os.str();
}


// ************************************************************************* //
