/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::seedTable

Description
    A table of (value, weight) rows read from a text file, sampled with
    probability weight/sum(weights). Rows are two numbers separated by
    blanks or a comma; '#' starts a comment; blank lines are skipped.
    Weights must be >= 0 with a positive sum. The file name is expanded
    (<constant>, $FOAM_CASE) and a relative name is relative to the case.

Usage
    \verbatim
    # value   weight
    1e-3      2
    2e-3      1
    \endverbatim

    seedTable t(dict, "file", runTime.path());
    label i = t.sampleIndex(rng);   // row i, then t.values()[i]

\*---------------------------------------------------------------------------*/

#ifndef seedTable_H
#define seedTable_H

#include "dictionary.H"
#include "scalarList.H"
#include "seedRandom.H"

namespace Foam
{

class seedTable
{
    //- The file read
    fileName file_;

    //- First column
    scalarList values_;

    //- Cumulative weights, normalised to end at 1
    scalarList cdf_;

public:

    //- Read the file named by dict's keyword (FatalIOError naming dict,
    //  keyword, file and line on a bad row)
    seedTable
    (
        const dictionary& dict,
        const word& keyword,
        const fileName& casePath
    );

    const fileName& file() const
    {
        return file_;
    }

    const scalarList& values() const
    {
        return values_;
    }

    //- Row drawn with probability weight/sum
    label sampleIndex(seedRandom& rng) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
