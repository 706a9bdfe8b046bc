/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bdf2.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace integratorModels
{
    defineTypeNameAndDebug(bdf2, 0);
    addToRunTimeSelectionTable(integratorModel, bdf2, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

fiberCore::BDF2Integrator Foam::integratorModels::bdf2::read
(
    const dictionary& coeffs
)
{
    const scalar tol = coeffs.getOrDefault<scalar>("tolerance", 1e-10);
    if (!(tol > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "tolerance " << tol << " must be > 0 (the largest change of"
            << " the step's rotations between two iterates, rad)"
            << exit(FatalIOError);
    }
    const label maxIter = coeffs.getOrDefault<label>("maxIterations", 50);
    if (maxIter < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "maxIterations " << maxIter << " must be >= 1"
            << exit(FatalIOError);
    }
    Info<< "        bdf2: tolerance " << tol << " rad, maxIterations "
        << maxIter << endl;
    return fiberCore::BDF2Integrator(tol, maxIter);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::integratorModels::bdf2::bdf2(const dictionary& dict)
:
    integratorModel(dict, typeName),
    scheme_(read(coeffs_))
{}


// ************************************************************************* //
