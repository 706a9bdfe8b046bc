/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::seedDistribution

Description
    A distribution of a positive quantity (fiber length L, diameter d),
    read from a sub-dictionary of fiberSeedDict:
      - fixed:   the value
      - uniform: uniform on [min, max)
      - normal:  mean and standard deviation sd, truncated to (0, inf) by
                 redrawing every value <= 0 (so the drawn mean exceeds mean
                 by sd phi(m)/Phi(m), m = mean/sd: under 1e-3 sd for
                 mean >= 3 sd; mean > 0 gives at most 2 draws on average)
      - table:   the values of a file of (value, weight) rows, each drawn
                 with probability weight/sum (see seedTable); values > 0

Usage
    \verbatim
    length   { distribution fixed;   value 1e-3; }
    length   { distribution uniform; min 5e-4; max 1.5e-3; }
    length   { distribution normal;  mean 1e-3; sd 2e-4; }
    length   { distribution table;   file "<constant>/lengths.dat"; }
    \endverbatim

    \table
        Property     | Description                         | Required | Default
        distribution | fixed, uniform, normal or table     | yes      |
        value        | fixed: the value                    | fixed    |
        min, max     | uniform: bounds, 0 < min <= max     | uniform  |
        mean, sd     | normal: mean > 0, sd >= 0           | normal   |
        file         | table: (value, weight) file         | table    |
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef seedDistribution_H
#define seedDistribution_H

#include "Enum.H"
#include "autoPtr.H"
#include "seedTable.H"

namespace Foam
{

class seedDistribution
{
public:

    enum class distributionType { fixed, uniform, normal, table };

    static const Enum<distributionType> distributionTypeNames;

private:

    //- The keyword of the sub-dictionary (for messages)
    word name_;

    distributionType type_;

    //- fixed: value; uniform: min, max; normal: mean, sd
    scalar a_;
    scalar b_;

    autoPtr<seedTable> table_;

public:

    //- Read the sub-dictionary parent.keyword
    seedDistribution
    (
        const dictionary& parent,
        const word& keyword,
        const fileName& casePath
    );

    //- One value (> 0)
    scalar sample(seedRandom& rng) const;

    //- A one-line description for the log
    string describe() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
