/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Checks of the flow fields the mesh-based flow providers read (frozen,
    timeSeries: flowLevel; live: the solver's fields), once, when they are
    read and before any arithmetic on them: a non-finite value (a NaN in
    a binary field, the result of a diverged run) would otherwise stop the
    run by a floating-point exception (SIGFPE) in the first operation,
    naming neither the field nor the cell.

    checkFinite stops with a FatalIOError (a FatalError during the
    construction of a function object only gives a warning) naming the
    field, its file, the number of non-finite values, the first cell (or
    boundary face) with its position and value, and the hint.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef flowFieldChecks_H
#define flowFieldChecks_H

#include "volFields.H"
#include "error.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace flowFieldChecks
{

//- A value without NaN or Inf (classification only: raises no
//  floating-point exception)
inline bool finite(const scalar s)
{
    return std::isfinite(s);
}

inline bool finite(const vector& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}


//- Stop if field f (read from file) holds a non-finite value, internal or
//  on a boundary face; what says where it comes from, hint what to do
template<class Type>
void checkFinite
(
    const GeometricField<Type, fvPatchField, volMesh>& f,
    const fileName& file,
    const string& hint
)
{
    const Field<Type>& in = f.primitiveField();
    label nCells = 0;
    label firstCell = -1;
    forAll(in, celli)
    {
        if (!finite(in[celli]))
        {
            if (firstCell < 0)
            {
                firstCell = celli;
            }
            ++nCells;
        }
    }
    label nFaces = 0;
    label firstPatch = -1;
    label firstFace = -1;
    forAll(f.boundaryField(), patchi)
    {
        const fvPatchField<Type>& pf = f.boundaryField()[patchi];
        forAll(pf, facei)
        {
            if (!finite(pf[facei]))
            {
                if (firstPatch < 0)
                {
                    firstPatch = patchi;
                    firstFace = facei;
                }
                ++nFaces;
            }
        }
    }
    if (nCells + nFaces == 0)
    {
        return;
    }

    // The string overload: the file is named in the message's "file:" line
    FatalIOErrorInFunction(static_cast<const string&>(file))
        << "Field " << f.name() << " (file " << file << ") has "
        << nCells << " non-finite (NaN or Inf) cell values of "
        << in.size();
    if (firstCell >= 0)
    {
        FatalIOError
            << ", the first in cell " << firstCell << " at "
            << f.mesh().C()[firstCell] << ": " << in[firstCell];
    }
    if (nFaces)
    {
        const fvPatch& p = f.mesh().boundary()[firstPatch];
        FatalIOError
            << "; and " << nFaces << " on boundary faces, the first on"
            << " patch " << p.name() << " face " << firstFace << " at "
            << p.Cf()[firstFace] << ": "
            << f.boundaryField()[firstPatch][firstFace];
    }
    FatalIOError << nl << hint.c_str() << exit(FatalIOError);
}

} // End namespace flowFieldChecks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
