/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "alphaProjection.H"
#include "flowProviderModel.H"
#include "coreVectors.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace freeSurfaceModels
{
    defineTypeNameAndDebug(alphaProjection, 0);
    addToRunTimeSelectionTable(freeSurfaceModel, alphaProjection, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- alphaTarget in (0.5, 1]: a target at 0.5 would leave centres at
    //  0.5 - roundoff
    Foam::scalar readTarget(const Foam::dictionary& coeffs)
    {
        using namespace Foam;
        const scalar a = coeffs.getOrDefault<scalar>("alphaTarget", 0.501);
        if (!(a > freeSurfaceModel::alphaFree && a <= 1))
        {
            FatalIOErrorInFunction(coeffs)
                << "Keyword alphaTarget in " << coeffs.name() << " is " << a
                << ": it must lie in (0.5, 1] (the alpha1 a fiber's centre"
                << " is projected onto, inside the matrix)"
                << exit(FatalIOError);
        }
        return a;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::freeSurfaceModels::alphaProjection::alphaProjection
(
    const dictionary& dict
)
:
    freeSurfaceModel(dict, typeName),
    alphaTarget_(readTarget(coeffs_)),
    maxIterations_
    (
        coeffs_.getCheckOrDefault<label>
        (
            "maxIterations", 20, labelMinMax::ge(1)
        )
    )
{
    Info<< "        the alpha1 = 0.5 iso-surface is a free surface: fibers"
        << " projected back along grad(alpha1) onto alpha1 = "
        << alphaTarget_ << " (at most " << maxIterations_
        << " steps)" << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::freeSurfaceModels::alphaProjection::stop
(
    const fiberCore::FiberSet& fibers,
    const int f,
    const int k,
    const scalar alpha,
    const vector& g,
    const scalar t
) const
{
    const int k0 = fibers.segBegin(f);
    const vector c
    (
        toFoam(fibers.x[fibers.hingeBegin(f) + k])
      + 0.5*fibers.l[k0 + k]*toFoam(fibers.p[k0 + k])
    );
    FatalErrorInFunction
        << "freeSurface alphaProjection, time " << t << ": fiber "
        << fibers.id[f] << " (" << fibers.nSegments(f) << " segments) has"
        << " segment " << k << " with its centre " << c << " at alpha1 "
        << alpha << " < 0.5 and cannot be brought back into the matrix"
        << " (|grad(alpha1)| " << mag(g) << " 1/m, after at most "
        << maxIterations_ << " projection steps): "
        << (mag(g) < VSMALL
            ? "a centre in the bulk of the gas, i.e. a fiber seeded in the"
              " gas or carried across the surface by more than a cell in"
              " one step (reduce deltaT)"
            : "raise maxIterations in " + coeffs_.name())
        << " (docs/model.md \"Fibers at a free surface\")"
        << exit(FatalError);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::freeSurfaceModels::alphaProjection::constrain
(
    fiberCore::FiberSet& fibers,
    const int f,
    const labelUList& cells,
    const flowProviderModel& flow,
    const scalar t
) const
{
    const int k0 = fibers.segBegin(f);
    const int h0 = fibers.hingeBegin(f);
    const int N = fibers.nSegments(f);
    vector total(Zero);
    for (label it = 0; ; ++it)
    {
        // The lowest alpha1 over the segment centres
        scalar aMin = GREAT;
        vector gMin(Zero);
        int kMin = 0;
        for (int k = 0; k < N; ++k)
        {
            const point c
            (
                toFoam(fibers.x[h0 + k])
              + 0.5*fibers.l[k0 + k]*toFoam(fibers.p[k0 + k])
            );
            vector g;
            const scalar a = flow.matrixFractionAt
            (
                c, k < cells.size() ? cells[k] : -1, t, g
            );
            if (a < aMin)
            {
                aMin = a;
                gMin = g;
                kMin = k;
            }
        }
        if (aMin >= alphaFree)
        {
            return mag(total);
        }
        const scalar g2 = magSqr(gMin);
        if (it == maxIterations_ || !(g2 > VSMALL))
        {
            stop(fibers, f, kMin, aMin, gMin, t);
        }

        // One Newton step of the worst centre onto alphaTarget, the whole
        // fiber rigidly
        const vector d((alphaTarget_ - aMin)/g2*gMin);
        const fiberCore::Vector3 de(toEigen(d));
        for (int i = 0; i <= N; ++i)
        {
            fibers.x[h0 + i] += de;
        }
        total += d;
    }
}


// ************************************************************************* //
