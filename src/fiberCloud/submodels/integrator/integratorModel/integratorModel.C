/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "integratorModel.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(integratorModel, 0);
    defineRunTimeSelectionTable(integratorModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::integratorModel::integratorModel
(
    const dictionary& dict,
    const word& type
)
:
    coeffs_(dict.subOrEmptyDict(type + "Coeffs")),
    solver_(fiberCore::ChainSolver::block),
    residualTol_
    (
        dict.getCheckOrDefault<scalar>
        (
            "residualTol", 1e-10, scalarMinMax::ge(0)
        )
    )
{
    const word solver(dict.getOrDefault<word>("solver", "block"));
    if (solver == "banded")
    {
        solver_ = fiberCore::ChainSolver::banded;
    }
    else if (solver != "block")
    {
        FatalIOErrorInFunction(dict)
            << "Unknown chain solver " << solver << " for keyword solver"
            << nl << "Valid solvers: (block banded)" << nl
            << exit(FatalIOError);
    }
    Info<< "        solver " << solver << ", residualTol " << residualTol_
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fiberCore::StepperSettings Foam::integratorModel::settings
(
    const fiberCore::HingeBending& bending
) const
{
    fiberCore::StepperSettings s;
    s.scheme = scheme();
    s.bending = bending;
    s.solver = solver_;
    s.residualTol = residualTol_;
    return s;
}


// ************************************************************************* //
