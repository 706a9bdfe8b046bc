/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "seedDistribution.H"
#include "MinMax.H"
#include "readChoice.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::seedDistribution::distributionType>
Foam::seedDistribution::distributionTypeNames
({
    { distributionType::fixed, "fixed" },
    { distributionType::uniform, "uniform" },
    { distributionType::normal, "normal" },
    { distributionType::table, "table" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seedDistribution::seedDistribution
(
    const dictionary& parent,
    const word& keyword,
    const fileName& casePath
)
:
    name_(keyword),
    type_(distributionType::fixed),
    a_(0),
    b_(0)
{
    const dictionary& dict = parent.subDict(keyword);
    type_ = readChoice(distributionTypeNames, dict, "distribution");

    switch (type_)
    {
        case distributionType::fixed:
        {
            a_ = dict.getCheck<scalar>("value", scalarMinMax::ge(VSMALL));
            break;
        }
        case distributionType::uniform:
        {
            a_ = dict.getCheck<scalar>("min", scalarMinMax::ge(VSMALL));
            b_ = dict.getCheck<scalar>("max", scalarMinMax::ge(a_));
            break;
        }
        case distributionType::normal:
        {
            a_ = dict.getCheck<scalar>("mean", scalarMinMax::ge(VSMALL));
            b_ = dict.getCheck<scalar>("sd", scalarMinMax::ge(0));
            break;
        }
        case distributionType::table:
        {
            table_.reset(new seedTable(dict, "file", casePath));
            for (const scalar v : table_->values())
            {
                if (!(v > 0))
                {
                    FatalIOErrorInFunction(dict)
                        << table_->file() << ": value " << v << " of "
                        << keyword << " is not > 0" << nl
                        << exit(FatalIOError);
                }
            }
            break;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::seedDistribution::sample(seedRandom& rng) const
{
    switch (type_)
    {
        case distributionType::fixed:
        {
            return a_;
        }
        case distributionType::uniform:
        {
            return rng.uniform(a_, b_);
        }
        case distributionType::normal:
        {
            // Truncated to (0, inf) by redrawing (header: the drawn mean)
            scalar v;
            do
            {
                v = a_ + b_*rng.normal();
            } while (!(v > 0));
            return v;
        }
        case distributionType::table:
        {
            return table_->values()[table_->sampleIndex(rng)];
        }
    }
    return a_;
}


Foam::string Foam::seedDistribution::describe() const
{
    OStringStream os;
    os  << name_ << ": " << distributionTypeNames[type_];
    switch (type_)
    {
        case distributionType::fixed:
            os  << " " << a_;
            break;
        case distributionType::uniform:
            os  << " [" << a_ << ", " << b_ << ")";
            break;
        case distributionType::normal:
            os  << " mean " << a_ << " sd " << b_ << " (truncated to > 0)";
            break;
        case distributionType::table:
            os  << " " << table_->file() << " (" << table_->values().size()
                << " rows)";
            break;
    }
    return os.str();
}


// ************************************************************************* //
