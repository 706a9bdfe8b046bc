/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "analytic.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{
    defineTypeNameAndDebug(analytic, 0);
    addToRunTimeSelectionTable(flowProviderModel, analytic, dictionary);
}
}


namespace
{
    fiberCore::Vector3 toEigen(const Foam::vector& v)
    {
        return fiberCore::Vector3(v.x(), v.y(), v.z());
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowProviderModels::analytic::analytic
(
    const dictionary& dict,
    const fvMesh& mesh,
    const scalar rho
)
:
    flowProviderModel(dict, typeName, mesh, rho)
{
    const word flow(coeffs_.get<word>("flow"));
    const scalar nu(coeffs_.getCheck<scalar>("nu", scalarMinMax::ge(0)));
    const scalar eta = rho_*nu;

    if (flow == "simpleShear")
    {
        const scalar gdot(coeffs_.get<scalar>("shearRate"));
        flow_.reset(new fiberCore::SimpleShearFlow(gdot, eta));
        Info<< "        simpleShear, shearRate " << gdot;
    }
    else if (flow == "planarExtension")
    {
        const scalar rate(coeffs_.get<scalar>("rate"));
        flow_.reset(new fiberCore::PlanarExtensionFlow(rate, eta));
        Info<< "        planarExtension, rate " << rate;
    }
    else if (flow == "uniform")
    {
        const vector U(coeffs_.get<vector>("U"));
        flow_.reset(new fiberCore::UniformFlow(toEigen(U), eta));
        Info<< "        uniform, U " << U;
    }
    else if (flow == "rigidRotation")
    {
        const vector Omega(coeffs_.get<vector>("Omega"));
        const vector origin
        (
            coeffs_.getOrDefault<vector>("origin", Zero)
        );
        flow_.reset
        (
            new fiberCore::RigidRotationFlow
            (
                toEigen(Omega), eta, toEigen(origin)
            )
        );
        Info<< "        rigidRotation, Omega " << Omega
            << " origin " << origin;
    }
    else
    {
        FatalIOErrorInFunction(coeffs_)
            << "Unknown analytic flow " << flow << " for keyword flow" << nl
            << nl << "Valid flows :" << nl
            << "(simpleShear planarExtension uniform rigidRotation)" << nl
            << exit(FatalIOError);
    }
    Info<< ", nu " << nu << " (eta = rho nu = " << eta << " Pa s)" << endl;
}


// ************************************************************************* //
