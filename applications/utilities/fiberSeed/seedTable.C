/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "seedTable.H"
#include "IFstream.H"
#include "stringOps.H"
#include "DynamicList.H"

#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seedTable::seedTable
(
    const dictionary& dict,
    const word& keyword,
    const fileName& casePath
)
:
    file_(dict.get<fileName>(keyword))
{
    file_.expand();
    if (!file_.isAbsolute())
    {
        file_ = casePath/file_;
    }

    IFstream is(file_);
    if (!is.good())
    {
        FatalIOErrorInFunction(dict)
            << "Cannot open the table " << file_ << " (keyword " << keyword
            << ")" << nl << exit(FatalIOError);
    }

    DynamicList<scalar> values;
    DynamicList<scalar> weights;
    string line;
    label lineNo = 0;
    while (is.getLine(line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != string::npos)
        {
            line.resize(hash);
        }
        std::replace(line.begin(), line.end(), ',', ' ');
        const auto cols = stringOps::splitSpace(line);
        if (cols.empty())
        {
            continue;
        }
        scalar v, w;
        if
        (
            cols.size() != 2
         || !readScalar(cols[0].str(), v)
         || !readScalar(cols[1].str(), w)
         || w < 0
        )
        {
            FatalIOErrorInFunction(dict)
                << file_ << " line " << lineNo << " (keyword " << keyword
                << "): expected 'value weight' with weight >= 0, read '"
                << line.c_str() << "'" << nl << exit(FatalIOError);
        }
        values.append(v);
        weights.append(w);
    }

    scalar sum = 0;
    for (const scalar w : weights)
    {
        sum += w;
    }
    if (!(sum > 0))
    {
        FatalIOErrorInFunction(dict)
            << file_ << " (keyword " << keyword << "): no rows, or the"
            << " weights sum to zero" << nl << exit(FatalIOError);
    }

    values_.transfer(values);
    cdf_.setSize(weights.size());
    scalar cum = 0;
    forAll(weights, i)
    {
        cum += weights[i];
        cdf_[i] = cum/sum;
    }
    cdf_.last() = 1;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::seedTable::sampleIndex(seedRandom& rng) const
{
    // First row whose cumulative weight exceeds u (rows of weight 0 are
    // never drawn)
    const scalar u = rng.sample01();
    const auto it = std::upper_bound(cdf_.cbegin(), cdf_.cend(), u);
    return std::min(label(it - cdf_.cbegin()), cdf_.size() - 1);
}


// ************************************************************************* //
