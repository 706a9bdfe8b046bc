/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "frozen.H"
#include "addToRunTimeSelectionTable.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{
    defineTypeNameAndDebug(frozen, 0);
    addToRunTimeSelectionTable(flowProviderModel, frozen, dictionary);
}
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::flowProviderModels::flowCaseDir
(
    const dictionary& coeffs,
    const fvMesh& fiberMesh
)
{
    fileName dir(coeffs.get<fileName>("case"));
    dir.expand();
    if (!dir.isAbsolute())
    {
        dir = fiberMesh.time().globalPath()/dir;
    }
    dir.clean();
    if (!isFile(dir/"system"/"controlDict"))
    {
        FatalIOErrorInFunction(coeffs)
            << "The flow case " << dir << " (keyword case) has no"
            << " system/controlDict" << exit(FatalIOError);
    }
    return dir;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::instant Foam::flowProviderModels::frozen::flowTime
(
    const instantList& times
) const
{
    if (times.empty())
    {
        FatalIOErrorInFunction(coeffs_)
            << "The flow case " << caseDir_ << " has no time directories"
            << " (keyword case)" << exit(FatalIOError);
    }

    ITstream& is = coeffs_.lookup("time");
    const token tok(is);
    if (tok.isWord() && tok.wordToken() == "latestTime")
    {
        return times.last();
    }
    if (tok.isNumber())
    {
        const scalar value = tok.number();
        for (const instant& i : times)
        {
            // Time names carry timePrecision digits: match relatively
            if (mag(i.value() - value) <= 1e-8*max(mag(value), 1))
            {
                return i;
            }
        }
        FatalIOErrorInFunction(coeffs_)
            << "Time " << value << " (keyword time) is not a time of"
            << " the flow case " << caseDir_ << nl
            << "Its times: " << times << exit(FatalIOError);
    }
    FatalIOErrorInFunction(coeffs_)
        << "Keyword time: expected latestTime or a time value, found "
        << tok.info() << exit(FatalIOError);
    return times.last();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flowProviderModels::frozen::frozen
(
    const dictionary& dict,
    const fvMesh& mesh,
    const scalar rho
)
:
    sampledFlowProvider(dict, typeName, mesh, rho),
    caseDir_(flowCaseDir(coeffs_, mesh))
{
    const word UName(coeffs_.getOrDefault<word>("U", "U"));
    level_.reset(new flowLevel(caseDir_, UName, rho_, coeffs_));
    const instant t(flowTime(level_->times()));
    Info<< "        case " << caseDir_ << ", time " << t.name()
        << ", field " << UName << endl;
    level_->load(t);
    sampler_.reset(new flowSampler(level_->mesh(), mesh));

    const volScalarField& eta = level_->eta();
    Info<< "        flow mesh " << level_->mesh().nCells() << " cells, "
        << (sampler_->sameMesh() ? "the fiber case's mesh"
            : "not the fiber case's mesh (octree search)")
        << "; eta " << gMin(eta.primitiveField()) << " .. "
        << gMax(eta.primitiveField()) << " Pa s"
        << (level_->twoPhase() ? " (two-phase mixture mu)" : "") << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::flowProviderModels::frozen::~frozen()
{
    // The search before the mesh it points into
    sampler_.clear();
    level_.clear();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::flowProviderModels::frozen::sample
(
    const fiberCore::Vector3* x,
    int n,
    double t,
    fiberCore::FlowSample* out
) const
{
    sampler_->sample(level_->interp(), nullptr, 0, x, n, out);
}


// ************************************************************************* //
