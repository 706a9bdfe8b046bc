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


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::List<Foam::periodicTransform> Foam::periodicTransforms
(
    const polyMesh& mesh
)
{
    // One transform per periodic pair (the pair's other patch gives the
    // inverse): translations by their direction, rotations by their tensor
    DynamicList<periodicTransform> basis;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        const auto* cpp = isA<cyclicPolyPatch>(pp);
        if (isA<coupledPolyPatch>(pp) && !isA<processorPolyPatch>(pp) && !cpp)
        {
            // A cyclicAMI (or other coupled patch) needs its own point
            // mapping: stop rather than park the segments that cross it
            // (a cyclicAMI is a coupledPolyPatch whose coupled() is false)
            FatalErrorInFunction
                << "fiberCloud: patch " << pp.name() << " of type "
                << pp.type() << " is not supported: periodic fibers need a"
                << " cyclic patch pair (translational or rotational)"
                << exit(FatalError);
        }
        if (!cpp)
        {
            continue;
        }
        periodicTransform T;
        if (!cpp->parallel())
        {
            if (cpp->forwardT().size() != 1)
            {
                FatalErrorInFunction
                    << "fiberCloud: cyclic patch " << pp.name()
                    << " has a non-uniform transform (" << cpp->forwardT().size()
                    << " rotation tensors): not supported" << exit(FatalError);
            }
            T.rotates = true;
            T.R = cpp->forwardT()[0];
            const point c
            (
                cpp->transform() == coupledPolyPatch::ROTATIONAL
              ? cpp->rotationCentre() : point::zero
            );
            T.s = c - (T.R & c);
            if (cpp->separated() && cpp->separation().size())
            {
                T.s -= cpp->separation()[0];
            }

            // Check the map on the faces: the neighbour's face centres onto
            // this patch's, or the reverse (the tensor's sense)
            const cyclicPolyPatch& nbr = cpp->neighbPatch();
            if (pp.size() && nbr.size())
            {
                const scalar tol = 1e-6*mag(mesh.bounds().span());
                const point a(pp.faceCentres()[0]);
                scalar err = GREAT;
                for (const point& b : nbr.faceCentres())
                {
                    err = min(err, mag(T.map(b) - a));
                }
                if (err > tol)
                {
                    // The inverse: R^T (x - s)
                    periodicTransform inv;
                    inv.rotates = true;
                    inv.R = T.R.T();
                    inv.s = -(inv.R & T.s);
                    scalar errInv = GREAT;
                    for (const point& b : nbr.faceCentres())
                    {
                        errInv = min(errInv, mag(inv.map(b) - a));
                    }
                    if (errInv > tol)
                    {
                        FatalErrorInFunction
                            << "fiberCloud: cyclic patch " << pp.name()
                            << ": its transform maps no face of "
                            << nbr.name() << " onto its first face ("
                            << min(err, errInv) << " m off)"
                            << exit(FatalError);
                    }
                    T = inv;
                }
            }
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

        bool known = false;
        for (const periodicTransform& b : basis)
        {
            if (b.rotates != T.rotates)
            {
                continue;
            }
            if (!T.rotates)
            {
                // Parallel to a known direction: the pair's other patch
                known = known
                 || mag(b.s ^ T.s) <= 1e-9*mag(b.s)*mag(T.s);
            }
            else
            {
                // The same rotation or its inverse: the other patch
                const scalar L = mag(mesh.bounds().span());
                known = known
                 || (
                        mag(b.R - T.R) < 1e-9 && mag(b.s - T.s) < 1e-9*L
                    )
                 || (
                        mag(b.R - T.R.T()) < 1e-9
                     && mag(b.s + (T.R.T() & T.s)) < 1e-9*L
                    );
            }
        }
        if (!known)
        {
            basis.append(T);
        }
    }

    // Each transform and its inverse, then the compositions of two
    DynamicList<periodicTransform> sign[2];
    for (const periodicTransform& b : basis)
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
        sign[0].append(inv);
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
