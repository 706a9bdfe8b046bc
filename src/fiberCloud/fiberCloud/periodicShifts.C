/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "periodicShifts.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::List<Foam::vector> Foam::periodicShifts(const polyMesh& mesh)
{
    // One vector per periodic direction (both patches of a pair give +-s)
    DynamicList<vector> basis;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        const auto* cpp = isA<cyclicPolyPatch>(pp);
        if (pp.coupled() && !isA<processorPolyPatch>(pp) && (!cpp || !cpp->parallel()))
        {
            // The chains are unwrapped by translations only: a rotational
            // cyclic would need the directions, rates and flow samples
            // rotated too, and a cyclicAMI its own point mapping. Stop
            // rather than park the segments that cross it
            FatalErrorInFunction
                << "fiberCloud: patch " << pp.name() << " of type "
                << pp.type() << (cpp ? " (rotational)" : "")
                << " is not supported: periodic fibers need a translational"
                << " cyclic (transform translational or coincidentFullMatch"
                << " with parallel planes)" << exit(FatalError);
        }
        if (!cpp || !cpp->separated() || cpp->separation().empty())
        {
            continue;
        }
        const vector s(cpp->separation()[0]);
        bool known = false;
        for (const vector& b : basis)
        {
            // Parallel to a known direction: the pair's other patch
            known = known || mag(b ^ s) <= 1e-9*mag(b)*mag(s);
        }
        if (!known && mag(s) > VSMALL)
        {
            basis.append(s);
        }
    }

    DynamicList<vector> shifts;
    forAll(basis, i)
    {
        shifts.append(basis[i]);
        shifts.append(-basis[i]);
    }
    forAll(basis, i)
    {
        for (label j = i + 1; j < basis.size(); ++j)
        {
            for (const scalar si : {-1.0, 1.0})
            {
                for (const scalar sj : {-1.0, 1.0})
                {
                    shifts.append(si*basis[i] + sj*basis[j]);
                }
            }
        }
    }
    return List<vector>(std::move(shifts));
}


// ************************************************************************* //
