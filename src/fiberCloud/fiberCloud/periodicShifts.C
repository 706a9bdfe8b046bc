/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "periodicShifts.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "SubField.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::periodicTransform Foam::periodicTransform::after
(
    const periodicTransform& b
) const
{
    periodicTransform c;
    c.rotates = rotates || b.rotates;
    if (c.rotates)
    {
        c.R = R & b.R;
        c.s = (R & b.s) + s;
    }
    else
    {
        c.s = s + b.s;
    }
    return c;
}


Foam::Ostream& Foam::operator<<(Ostream& os, const periodicTransform& T)
{
    if (T.rotates)
    {
        os  << "(R " << T.R << " s " << T.s << ')';
    }
    else
    {
        os  << T.s;
    }
    return os;
}


bool Foam::anyRotates(const UList<periodicTransform>& T)
{
    for (const periodicTransform& t : T)
    {
        if (t.rotates)
        {
            return true;
        }
    }
    return false;
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- The inverse transform: R^T (x - s)
    periodicTransform inverse(const periodicTransform& b)
    {
        periodicTransform inv;
        inv.rotates = b.rotates;
        if (b.rotates)
        {
            inv.R = b.R.T();
            inv.s = -(inv.R & b.s);
        }
        else
        {
            inv.s = -b.s;
        }
        return inv;
    }

    //- The largest distance of the first face centre of pp from the
    //  images of the neighbour's face centres under T
    scalar mapError
    (
        const periodicTransform& T,
        const polyPatch& pp,
        const polyPatch& nbr
    )
    {
        const point a(pp.faceCentres()[0]);
        scalar err = GREAT;
        for (const point& b : nbr.faceCentres())
        {
            err = min(err, mag(T.map(b) - a));
        }
        return err;
    }

    //- The rotation of a non-parallel cyclic, in the sense that maps the
    //  neighbour's face centres onto this patch's
    periodicTransform rotation
    (
        const polyMesh& mesh,
        const cyclicPolyPatch& cpp
    )
    {
        if (cpp.forwardT().size() != 1)
        {
            FatalErrorInFunction
                << "fiberCloud: cyclic patch " << cpp.name()
                << " has a non-uniform transform (" << cpp.forwardT().size()
                << " rotation tensors): not supported" << exit(FatalError);
        }
        periodicTransform T;
        T.rotates = true;
        T.R = cpp.forwardT()[0];
        const point c
        (
            cpp.transform() == coupledPolyPatch::ROTATIONAL
          ? cpp.rotationCentre() : point::zero
        );
        T.s = c - (T.R & c);
        if (cpp.separated() && cpp.separation().size())
        {
            T.s -= cpp.separation()[0];
        }

        // Check the map on the faces (the tensor's sense)
        const cyclicPolyPatch& nbr = cpp.neighbPatch();
        if (!cpp.size() || !nbr.size())
        {
            return T;
        }
        const scalar tol = 1e-6*mag(mesh.bounds().span());
        const scalar err = mapError(T, cpp, nbr);
        if (err <= tol)
        {
            return T;
        }
        const periodicTransform inv(inverse(T));
        const scalar errInv = mapError(inv, cpp, nbr);
        if (errInv > tol)
        {
            FatalErrorInFunction
                << "fiberCloud: cyclic patch " << cpp.name()
                << ": its transform maps no face of "
                << nbr.name() << " onto its first face ("
                << min(err, errInv) << " m off)"
                << exit(FatalError);
        }
        return inv;
    }

    //- T (a cyclic's transform) is in the basis already: the pair's other
    //  patch (parallel translation, the same rotation or its inverse)
    bool known
    (
        const UList<periodicTransform>& basis,
        const periodicTransform& T,
        const scalar L
    )
    {
        for (const periodicTransform& b : basis)
        {
            if (b.rotates != T.rotates)
            {
                continue;
            }
            if (!T.rotates)
            {
                if (mag(b.s ^ T.s) <= 1e-9*mag(b.s)*mag(T.s))
                {
                    return true;
                }
            }
            else if
            (
                (mag(b.R - T.R) < 1e-9 && mag(b.s - T.s) < 1e-9*L)
             || (
                    mag(b.R - T.R.T()) < 1e-9
                 && mag(b.s + (T.R.T() & T.s)) < 1e-9*L
                )
            )
            {
                return true;
            }
        }
        return false;
    }

    //- One transform per periodic pair (the pair's other patch gives the
    //  inverse): translations by their direction, rotations by their tensor
    DynamicList<periodicTransform> basisTransforms(const polyMesh& mesh)
    {
        DynamicList<periodicTransform> basis;
        const scalar L = mag(mesh.bounds().span());
        for (const polyPatch& pp : mesh.boundaryMesh())
        {
            const auto* cpp = isA<cyclicPolyPatch>(pp);
            if
            (
                isA<coupledPolyPatch>(pp) && !isA<processorPolyPatch>(pp)
             && !cpp
            )
            {
                // A cyclicAMI (or other coupled patch) needs its own point
                // mapping: stop rather than park the segments that cross it
                FatalErrorInFunction
                    << "fiberCloud: patch " << pp.name() << " of type "
                    << pp.type() << " is not supported: periodic fibers need"
                    << " a cyclic patch pair (translational or rotational)"
                    << exit(FatalError);
            }
            periodicTransform T;
            if (!cpp)
            {
                continue;
            }
            else if (!cpp->parallel())
            {
                T = rotation(mesh, *cpp);
            }
            else if (cpp->separated() && cpp->separation().size())
            {
                T.s = cpp->separation()[0];
                if (mag(T.s) <= VSMALL)
                {
                    continue;
                }
            }
            else
            {
                continue;
            }
            if (!known(basis, T, L))
            {
                basis.append(T);
            }
        }
        return basis;
    }
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::List<Foam::periodicTransform> Foam::periodicTransforms
(
    const polyMesh& mesh
)
{
    const DynamicList<periodicTransform> basis(basisTransforms(mesh));

    // Each transform and its inverse, then the compositions of two
    DynamicList<periodicTransform> sign[2];
    for (const periodicTransform& b : basis)
    {
        sign[0].append(inverse(b));
        sign[1].append(b);
    }
    DynamicList<periodicTransform> shifts;
    forAll(basis, i)
    {
        shifts.append(sign[1][i]);
        shifts.append(sign[0][i]);
    }
    forAll(basis, i)
    {
        for (label j = i + 1; j < basis.size(); ++j)
        {
            for (const label si : {0, 1})
            {
                for (const label sj : {0, 1})
                {
                    shifts.append(sign[si][i].after(sign[sj][j]));
                }
            }
        }
    }
    return List<periodicTransform>(std::move(shifts));
}


// ************************************************************************* //
