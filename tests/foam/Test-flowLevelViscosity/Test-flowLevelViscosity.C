/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    Test-flowLevelViscosity

Description
    Does the frozen flow provider's viscosity reproduce the flow solver's
    own? flowLevel (what frozen and timeSeries read a flow case with)
    loads U of time -UTime of the flow case -flowCase and evaluates its
    viscosity; this compares it, cell by cell, with a viscosity field the
    solver wrote at time -nuTime:

    - single phase (simpleFoam, BirdCarreau): the written "nu" of the same
      iteration (simpleFoam corrects nu after the U and p solves, so nu and
      U of one write belong together): eta/rho = nu with rho 1 here;
    - two phases (interFoam, -phase water: a BirdCarreau phase): interFoam
      corrects the mixture before the U solve, so the "nu1" written at
      t^n comes from U of t^(n-1). In the cells where alpha.<phase> of
      -UTime is 1, eta = rho1 nu1, so eta/rho1 must equal nu1.

    Prints one line
        ratio <max_i |diff_i|/bound_i> maxRelDiff <max_i |diff_i|/nu_i>
        cells <n> nuMin <..> nuMax <..>
    and leaves the verdict to the caller (the same program shows the lag
    of interFoam's nu1 when given the wrong pair of times).

    The bound, for U and nu written with p significant digits, eps =
    0.5e(1-p) the relative rounding of each written value:
    - each velocity component the solver held differs from the written one
      by <= eps Umax (Umax: the largest component magnitude, cells and
      boundary faces), a face value by <= sqrt(3) eps Umax;
    - the Gauss gradient (1/V) sum_f S_f U_f then by
      |dG| <= sqrt(3) eps Umax sum_f |S_f|/V (all faces of the cell: an
      upper bound in 2-D, where the empty faces add nothing);
    - the strain rate S = sqrt(2)|symm G| by dS <= sqrt(2)|dG|;
    - BirdCarreau nu = nuInf + (nu0 - nuInf)(1 + (k S)^2)^((n - 1)/2) has
      |dnu/dS| = (nu0 - nuInf)|n - 1| k x (1 + x^2)^((n - 3)/2) with
      x = k S, <= (nu0 - nuInf)|n - 1| k/2 for n <= 1 (x/(1 + x^2) <= 1/2);
    - plus the rounding of the written nu itself (eps nu) and of the
      evaluation (1e-13 nu, a few hundred ulps).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "flowLevel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addOption("flowCase", "dir", "the flow case");
    argList::addOption("UTime", "time", "the time of U that flowLevel loads");
    argList::addOption("nuTime", "time", "the time of the written viscosity");
    argList::addOption("field", "name", "the written viscosity (nu, nu1)");
    argList::addOption("phase", "name", "two phases: the BirdCarreau phase");
    argList::addOption("precision", "p", "the cases' writePrecision");

    #include "setRootCase.H"

    const fileName flowCase(args.get<fileName>("flowCase").toAbsolute());
    const word UTime(args.get<word>("UTime"));
    const word nuTime(args.get<word>("nuTime"));
    const word fieldName(args.get<word>("field"));
    const word phase(args.getOrDefault<word>("phase", word::null));
    const label precision(args.get<label>("precision"));
    const scalar eps = 0.5*pow(10.0, 1 - precision);

    dictionary coeffs;
    coeffs.add("interpolation", "cellCentreGradient");
    flowLevel level(flowCase, "U", 1, coeffs);

    // Both times must be written times of the flow case
    const instantList times(level.times());
    auto find = [&](const word& name)
    {
        for (const instant& i : times)
        {
            if (i.name() == name)
            {
                return i;
            }
        }
        FatalErrorInFunction
            << "Time " << name << " not found in " << flowCase
            << exit(FatalError);
        return instant();
    };
    const instant nuInstant(find(nuTime));
    level.load(find(UTime));

    const fvMesh& mesh = level.mesh();
    const IOdictionary transportDict
    (
        IOobject
        (
            "transportProperties", mesh.time().constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    const dictionary& model =
        phase.empty() ? transportDict : transportDict.subDict(phase);
    const dictionary& carreau = model.subDict("BirdCarreauCoeffs");
    const scalar nu0 = carreau.get<scalar>("nu0");
    const scalar nuInf = carreau.get<scalar>("nuInf");
    const scalar k = carreau.get<scalar>("k");
    const scalar n = carreau.get<scalar>("n");
    const scalar rho = phase.empty() ? 1 : model.get<scalar>("rho");
    const scalar lipschitz = 0.5*(nu0 - nuInf)*mag(n - 1)*k;

    // The written viscosity (unregistered: flowLevel's mixture registers
    // its own nu1)
    const volScalarField written
    (
        IOobject
        (
            fieldName, nuInstant.name(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        ),
        mesh
    );
    autoPtr<volScalarField> alpha;
    if (!phase.empty())
    {
        alpha.reset
        (
            new volScalarField
            (
                IOobject
                (
                    "alpha." + phase, UTime, mesh,
                    IOobject::MUST_READ, IOobject::NO_WRITE, false
                ),
                mesh
            )
        );
    }

    const volVectorField U
    (
        IOobject
        (
            "U", UTime, mesh, IOobject::MUST_READ, IOobject::NO_WRITE, false
        ),
        mesh
    );
    scalar Umax = cmptMax(cmptMag(gMax(cmptMag(U.primitiveField()))));
    forAll(U.boundaryField(), patchi)
    {
        for (const vector& u : U.boundaryField()[patchi])
        {
            Umax = max(Umax, cmptMax(cmptMag(u)));
        }
    }

    // sum_f |S_f| over each cell's faces
    scalarField areaSum(mesh.nCells(), 0);
    const scalarField magSf(mag(mesh.faceAreas()));
    forAll(mesh.faceOwner(), facei)
    {
        areaSum[mesh.faceOwner()[facei]] += magSf[facei];
    }
    forAll(mesh.faceNeighbour(), facei)
    {
        areaSum[mesh.faceNeighbour()[facei]] += magSf[facei];
    }

    scalar ratio = 0, maxRel = 0, nuMin = GREAT, nuMax = 0;
    label nCells = 0;
    const scalarField& eta = level.eta().primitiveField();
    forAll(eta, celli)
    {
        if (alpha.valid() && alpha()[celli] != 1)
        {
            continue;
        }
        const scalar nuW = written[celli];
        const scalar diff = mag(eta[celli]/rho - nuW);
        const scalar dG =
            Foam::sqrt(scalar(3))*eps*Umax*areaSum[celli]/mesh.V()[celli];
        const scalar bound =
            lipschitz*Foam::sqrt(scalar(2))*dG + (eps + 1e-13)*nuW;
        ratio = max(ratio, diff/bound);
        maxRel = max(maxRel, diff/nuW);
        nuMin = min(nuMin, nuW);
        nuMax = max(nuMax, nuW);
        ++nCells;
    }

    Info<< "ratio " << ratio << " maxRelDiff " << maxRel
        << " cells " << nCells << " nuMin " << nuMin << " nuMax " << nuMax
        << endl;

    return 0;
}


// ************************************************************************* //
