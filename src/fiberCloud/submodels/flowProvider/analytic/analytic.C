/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "analytic.H"
#include "addToRunTimeSelectionTable.H"
#include "MinMax.H"
#include "checkedScalarEntry.H"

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
    //- The analytic flows, for messages
    const char* const flows =
        "(simpleShear planarExtension uniform rigidRotation squeeze)";

    fiberCore::Vector3 toEigen(const Foam::vector& v)
    {
        return fiberCore::Vector3(v.x(), v.y(), v.z());
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::word Foam::flowProviderModels::analytic::requiredKey
(
    const word& flow,
    const word& key,
    const char* what
) const
{
    if (!coeffs_.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword '" << key << "' missing in " << coeffs_.name()
            << ": flow " << flow << " needs " << key << ", " << what
            << exit(FatalIOError);
    }
    return key;
}


void Foam::flowProviderModels::analytic::selectSqueeze(const scalar eta)
{
    // Dissertation 4.2: mould walls at z = +-h/2 close at a constant speed,
    // h(t) = h0 - closingSpeed (t - startTime)
    const scalar h0
    (
        checkedScalarEntry::get
        (
            coeffs_, requiredKey("squeeze", "h0", "the gap [m] at startTime"),
            checkedScalarEntry::positive(),
            "the gap between the mould walls [m] at startTime"
        )
    );
    const scalar speed
    (
        checkedScalarEntry::get
        (
            coeffs_,
            requiredKey
            (
                "squeeze", "closingSpeed", "-dh/dt [m/s], > 0 closes the gap"
            ),
            checkedScalarEntry::positive(),
            "the mould closing speed -dh/dt [m/s]"
        )
    );
    const scalar t0(coeffs_.getOrDefault<scalar>("startTime", 0));
    const bool pre(coeffs_.getOrDefault<bool>("precompress", false));
    if (h0 + speed*t0 <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "flow squeeze in " << coeffs_.name() << ": h(0) = h0 -"
            << " closingSpeed (0 - startTime) = " << h0 + speed*t0
            << " m: the gap has closed before time 0 (startTime "
            << t0 << ")" << exit(FatalIOError);
    }
    // The core's h(t) = h0c + hdot t with h0c = h(0)
    flow_.reset
    (
        new fiberCore::SqueezeFlow(h0 + speed*t0, -speed, eta, pre)
    );
    Info<< "        squeeze" << (pre ? " (precompress, eq. 39)" : " (eq. 40)")
        << ", h0 " << h0 << " m at startTime " << t0 << " s, closingSpeed "
        << speed << " m/s: the gap closes at time " << t0 + h0/speed;
}


void Foam::flowProviderModels::analytic::selectFlow
(
    const word& flow,
    const scalar eta
)
{
    if (flow == "simpleShear")
    {
        const scalar gdot(coeffs_.get<scalar>
        (
            requiredKey
            (
                flow,
                "shearRate",
                "the shear rate [1/s]: u = (shearRate y, 0, 0)"
            )
        ));
        flow_.reset(new fiberCore::SimpleShearFlow(gdot, eta));
        Info<< "        simpleShear, shearRate " << gdot;
    }
    else if (flow == "planarExtension")
    {
        const scalar rate(coeffs_.get<scalar>
        (
            requiredKey
            (
                flow,
                "rate",
                "the extension rate [1/s]: u = rate (x, -y, 0)"
            )
        ));
        flow_.reset(new fiberCore::PlanarExtensionFlow(rate, eta));
        Info<< "        planarExtension, rate " << rate;
    }
    else if (flow == "uniform")
    {
        const vector U(coeffs_.get<vector>
        (
            requiredKey
            (
                flow,
                "U",
                "the velocity [m/s], a vector, e.g. U (0.1 0 0);"
            )
        ));
        flow_.reset(new fiberCore::UniformFlow(toEigen(U), eta));
        Info<< "        uniform, U " << U;
    }
    else if (flow == "rigidRotation")
    {
        const vector Omega(coeffs_.get<vector>
        (
            requiredKey
            (
                flow,
                "Omega",
                "the angular velocity [rad/s], a vector, e.g. Omega (0 0 1);"
            )
        ));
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
    else if (flow == "squeeze")
    {
        selectSqueeze(eta);
    }
    else
    {
        FatalIOErrorInFunction(coeffs_)
            << "Unknown analytic flow " << flow << " for keyword flow" << nl
            << nl << "Valid flows :" << nl << flows << nl
            << exit(FatalIOError);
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
    if (!coeffs_.found("flow", keyType::LITERAL))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword flow missing in " << coeffs_.name() << ": one of "
            << flows << exit(FatalIOError);
    }
    const word flow(coeffs_.get<word>("flow", keyType::LITERAL));
    // eta = rho nu > 0: a vanishing viscosity makes the chain system
    // singular
    const scalar nu
    (
        checkedScalarEntry::get
        (
            coeffs_, "nu", checkedScalarEntry::positive(),
            "the matrix's kinematic viscosity [m^2/s] (eta = rho nu)"
        )
    );
    const scalar eta = rho_*nu;

    selectFlow(flow, eta);
    Info<< ", nu " << nu << " (eta = rho nu = " << eta << " Pa s)" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::flowProviderModels::analytic::sample
(
    const fiberCore::Vector3* x,
    int n,
    double t,
    fiberCore::FlowSample* out
) const
{
    try
    {
        flow_->sample(x, n, t, out);
    }
    catch (const std::exception& e)
    {
        // The squeeze flow past the closing of its gap
        FatalErrorInFunction
            << coeffs_.name() << ", time " << t << ": " << e.what()
            << exit(FatalError);
    }
}


// ************************************************************************* //
