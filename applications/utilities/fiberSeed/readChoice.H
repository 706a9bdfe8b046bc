/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Function
    Foam::readChoice

Description
    Read a word keyword of dict that must be one of the names of an Enum:
    an unknown name gives a FatalIOError that names the dictionary, the
    keyword, the value read and the valid names (Enum::get names neither
    the keyword nor the choices' meaning).

Usage
    const seedMethod m = readChoice(seedMethodNames, dict, "method");
    const packingType p =
        readChoice(packingTypeNames, dict, "packing", packingType::rsa);

\*---------------------------------------------------------------------------*/

#ifndef readChoice_H
#define readChoice_H

#include "Enum.H"
#include "dictionary.H"

namespace Foam
{

//- The required keyword key of dict, one of names
template<class EnumType>
EnumType readChoice
(
    const Enum<EnumType>& names,
    const dictionary& dict,
    const word& key
)
{
    const word name(dict.get<word>(key));
    if (!names.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << key << " '" << name << "' in dictionary "
            << dict.name() << nl << "Valid " << key << " entries: "
            << names.toc() << nl << exit(FatalIOError);
    }
    return names[name];
}


//- The optional keyword key of dict, one of names, deflt if absent
template<class EnumType>
EnumType readChoice
(
    const Enum<EnumType>& names,
    const dictionary& dict,
    const word& key,
    const EnumType deflt
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return readChoice(names, dict, key);
}

} // End namespace Foam

#endif

// ************************************************************************* //
