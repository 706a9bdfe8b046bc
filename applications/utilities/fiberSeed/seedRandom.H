/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::seedRandom

Description
    The random stream of fiberSeed: std::mt19937_64 (its output sequence is
    fixed by the C++ standard) with the project's own transforms, so that
    one seed gives the same cloud with any compiler and standard library
    (std::uniform_real_distribution and friends are implementation-defined).
      - sample01: the top 53 bits of one draw, uniform on [0, 1)
      - normal:   Box-Muller from two draws (the second value is dropped)
      - unitVector: uniform on the sphere (z = 2u - 1, azimuth 2 pi u')

Usage
    seedRandom rng(seed);
    scalar u = rng.sample01();

\*---------------------------------------------------------------------------*/

#ifndef seedRandom_H
#define seedRandom_H

#include "vector.H"
#include "label.H"
#include "mathematicalConstants.H"

#include <cstdint>
#include <random>

namespace Foam
{

class seedRandom
{
    std::mt19937_64 engine_;

public:

    explicit seedRandom(const std::uint64_t seed)
    :
        engine_(seed)
    {}

    //- Uniform on [0, 1)
    scalar sample01()
    {
        return scalar(engine_() >> 11)*0x1.0p-53;
    }

    //- Uniform on [a, b)
    scalar uniform(const scalar a, const scalar b)
    {
        return a + (b - a)*sample01();
    }

    //- Standard normal (Box-Muller; 1 - u is in (0, 1], so the log is finite)
    scalar normal()
    {
        const scalar r = std::sqrt(-2*std::log(1 - sample01()));
        return r*std::cos(constant::mathematical::twoPi*sample01());
    }

    //- Uniform on the unit sphere
    vector unitVector()
    {
        const scalar z = 2*sample01() - 1;
        const scalar phi = constant::mathematical::twoPi*sample01();
        const scalar s = std::sqrt(max(scalar(0), 1 - z*z));
        return vector(s*std::cos(phi), s*std::sin(phi), z);
    }

    //- Standard normal vector (isotropic)
    vector normalVector()
    {
        const scalar x = normal();
        const scalar y = normal();
        return vector(x, y, normal());
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
