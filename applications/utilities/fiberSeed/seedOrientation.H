/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::seedOrientation

Description
    The direction p of a seeded (straight) fiber, from the sub-dictionary
    orientation of fiberSeedDict:
      - random3D:     uniform on the unit sphere
      - randomPlanar: uniform in the plane normal to normal
      - aligned:      direction
      - histogram:    in the plane normal to normal, at the angle phi
                      [degrees] from direction (projected into the plane,
                      towards normal ^ direction), drawn from a file of
                      (bin-centre angle, weight) rows with equal bin widths
                      w = phi_1 - phi_0: a bin with probability
                      weight/sum, then uniform within [phi - w/2, phi + w/2).
                      Fibers are axial (p and -p are the same), so
                      bins over [-90, 90) cover all directions
                      (MODEL.md "Orientation measures").

    perturb() and rotate() are the orientation moves of the overlap
    relaxation (fiberSeed, packing relax): a symmetric random rotation, and
    a given small rotation, that keep the distribution's support
    (random3D: any; randomPlanar: about normal; aligned and histogram:
    none).

Usage
    \verbatim
    orientation { type random3D; }
    orientation { type randomPlanar; normal (0 0 1); }
    orientation { type aligned; direction (1 0 0); }
    orientation
    {
        type        histogram;
        normal      (0 0 1);
        direction   (1 0 0);                // phi = 0
        file        "<constant>/angles.dat"; // phi [deg], weight
    }
    \endverbatim

    \table
        Property  | Description                             | Required | Default
        type      | random3D randomPlanar aligned histogram | yes      |
        normal    | randomPlanar, histogram: plane normal   | those    |
        direction | aligned; histogram: phi = 0 direction   | those    |
        file      | histogram: (angle [deg], weight) rows   | histogram |
    \endtable

\*---------------------------------------------------------------------------*/

#ifndef seedOrientation_H
#define seedOrientation_H

#include "Enum.H"
#include "autoPtr.H"
#include "seedTable.H"

namespace Foam
{

class seedOrientation
{
public:

    enum class orientationType { random3D, randomPlanar, aligned, histogram };

    static const Enum<orientationType> orientationTypeNames;

private:

    orientationType type_;

    //- Plane normal (randomPlanar, histogram)
    vector normal_;

    //- aligned: the direction; histogram: phi = 0, in the plane
    vector e1_;

    //- normal ^ e1 (histogram: phi = 90 degrees)
    vector e2_;

    //- histogram: bins and their width [rad]
    autoPtr<seedTable> table_;
    scalar binWidth_;

public:

    //- Read the sub-dictionary parent.orientation
    seedOrientation(const dictionary& parent, const fileName& casePath);

    orientationType type() const
    {
        return type_;
    }

    //- Plane normal (randomPlanar, histogram), direction (aligned)
    const vector& axis() const
    {
        return type_ == orientationType::aligned ? e1_ : normal_;
    }

    //- One direction
    vector sample(seedRandom& rng) const;

    //- A symmetric random rotation of p of angle scale sigma [rad]
    vector perturb(const vector& p, const scalar sigma, seedRandom& rng)
        const;

    //- p rotated by the small rotation vector theta [rad], restricted to
    //  the support (randomPlanar: its component along normal; aligned,
    //  histogram: none)
    vector rotate(const vector& p, const vector& theta) const;

    //- A one-line description for the log
    string describe() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
