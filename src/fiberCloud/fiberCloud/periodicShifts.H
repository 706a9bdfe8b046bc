/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::periodicTransform

Function
    Foam::periodicTransforms

Description
    The rigid transforms x -> R x + s that map a point beyond a cyclic
    patch pair back into a mesh. A translational (separated) cyclic gives
    R = I and s = +- its separation vector; a rotational cyclic gives the
    rotation R (the patch's forwardT, and its inverse reverseT) about the
    patch's rotation centre c, s = c - R c. Two pairs of different
    directions add their compositions (a box periodic in two or three
    directions: the sums of two translations, bit for bit as before).
    Empty when the mesh has no cyclic patches. cyclicAMI and other
    coupled patches that are neither cyclic nor processor patches stop the
    run with a FatalError naming the patch.

    The fiber chains are kept unwrapped (each fiber continuous from its
    first hinge, in the frame of the particle of that segment); a segment
    centre or a flow sample point that lies outside the mesh is tried
    again mapped by each of these transforms, and the vectors that go with
    it (direction, rates, sampled velocity) are rotated by R.

Usage
    const List<periodicTransform> T(periodicTransforms(mesh));
    const point y(T[i].map(x));

SourceFiles
    periodicShifts.C

\*---------------------------------------------------------------------------*/

#ifndef periodicShifts_H
#define periodicShifts_H

#include "polyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- A rigid transform x -> R x + s (R = I: a translation)
struct periodicTransform
{
    //- Rotation (I when !rotates)
    tensor R = tensor::I;

    //- Translation after the rotation
    vector s = Zero;

    //- R is not the identity
    bool rotates = false;

    //- The image of a point: x + s for a translation (bit for bit)
    point map(const point& x) const
    {
        return rotates ? point((R & x) + s) : point(x + s);
    }

    //- The image of a vector (direction, velocity): R v
    vector rotate(const vector& v) const
    {
        return rotates ? vector(R & v) : v;
    }

    //- The vector back from the image frame: R^T v
    vector rotateBack(const vector& v) const
    {
        return rotates ? vector(v & R) : v;
    }

    //- The composition: first b, then this
    periodicTransform after(const periodicTransform& b) const;
};


Ostream& operator<<(Ostream& os, const periodicTransform& T);

//- The periodic transforms of the mesh's cyclic patches
List<periodicTransform> periodicTransforms(const polyMesh& mesh);

//- Any of the transforms rotates
bool anyRotates(const UList<periodicTransform>& T);

} // End namespace Foam

#endif

// ************************************************************************* //
