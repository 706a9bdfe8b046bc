/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    A scalar entry of a sub-model dictionary checked against its range,
    for the flow provider and wall models. Out of range, a FatalIOError
    names the dictionary, the keyword, the value, what the entry is and
    the valid range (OpenFOAM's getCheck says "invalid input" only).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef checkedScalarEntry_H
#define checkedScalarEntry_H

#include "dictionary.H"
#include "error.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace checkedScalarEntry
{

//- A range [lo, hi] with open (excluded) or closed ends; hi GREAT: none
struct range
{
    scalar lo;
    bool loOpen;
    scalar hi;
    bool hiOpen;

    bool contains(const scalar x) const
    {
        // (written so that a NaN is outside)
        return (loOpen ? x > lo : x >= lo) && (hiOpen ? x < hi : x <= hi);
    }
};

inline Ostream& operator<<(Ostream& os, const range& r)
{
    if (r.hi >= GREAT)
    {
        os << (r.loOpen ? "> " : ">= ") << r.lo;
    }
    else
    {
        os << "in " << (r.loOpen ? '(' : '[') << r.lo << ", " << r.hi
            << (r.hiOpen ? ')' : ']');
    }
    return os;
}

//- x > 0
inline range positive()
{
    return range{0, true, GREAT, false};
}

//- x >= 0
inline range nonNegative()
{
    return range{0, false, GREAT, false};
}

//- 0 < x <= 1
inline range fraction()
{
    return range{0, true, 1, false};
}


//- Stop unless x (the value of keyword key of dict) is in r
inline void check
(
    const dictionary& dict,
    const word& key,
    const scalar x,
    const range& r,
    const string& what
)
{
    if (!r.contains(x))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword " << key << " in " << dict.name() << " is " << x
            << ": " << what.c_str() << ", must be " << r
            << exit(FatalIOError);
    }
}


//- The required entry key of dict, in r
inline scalar get
(
    const dictionary& dict,
    const word& key,
    const range& r,
    const string& what
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword " << key << " missing in " << dict.name() << ": "
            << what.c_str() << ", " << r << exit(FatalIOError);
    }
    const scalar x(dict.get<scalar>(key, keyType::LITERAL));
    check(dict, key, x, r, what);
    return x;
}


//- The optional entry key of dict (deflt if absent), in r
inline scalar getOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const range& r,
    const string& what
)
{
    const scalar x
    (
        dict.getOrDefault<scalar>(key, deflt, keyType::LITERAL)
    );
    check(dict, key, x, r, what);
    return x;
}

} // End namespace checkedScalarEntry
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
