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
    residualTol_(1e-10)
{
    // <model>Coeffs, or the form of earlier releases (directly in dict)
    const auto from = [&](const word& key) -> const dictionary&
    {
        if (!coeffs_.found(key) && dict.found(key))
        {
            Info<< "        (integrator/" << key << ": write it in "
                << type << "Coeffs; the old place is still read)" << endl;
            return dict;
        }
        return coeffs_;
    };
    residualTol_ = from("residualTol").getCheckOrDefault<scalar>
    (
        "residualTol", 1e-10, scalarMinMax::ge(0)
    );
    const dictionary& sd = from("solver");
    const word solver(sd.getOrDefault<word>("solver", "block"));
    if (solver == "banded")
    {
        solver_ = fiberCore::ChainSolver::banded;
    }
    else if (solver != "block")
    {
        FatalIOErrorInFunction(sd)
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
    s.integrator = &core();
    s.bending = bending;
    s.solver = solver_;
    s.residualTol = residualTol_;
    return s;
}


// ************************************************************************* //
