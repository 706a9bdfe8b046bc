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


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    //- The names of written times, for messages (at most 12 listed)
    std::string timeNames(const Foam::instantList& times)
    {
        const Foam::label n = times.size();
        std::string s;
        for (Foam::label i = 0; i < n; ++i)
        {
            if (n > 12 && i == 6)
            {
                s += " ...";
                i = n - 6;
            }
            s += (s.empty() ? "" : " ") + times[i].name();
        }
        return s.empty() ? std::string("none") : s;
    }
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::flowProviderModels::flowCaseDir
(
    const dictionary& coeffs,
    const fvMesh& fiberMesh
)
{
    const fileName& here = fiberMesh.time().globalPath();
    if (!coeffs.found("case", keyType::LITERAL))
    {
        FatalIOErrorInFunction(coeffs)
            << "Keyword case missing in " << coeffs.name() << ": the"
            << " directory of the flow case (absolute, or relative to the"
            << " fiber case " << here << "), e.g. case \"../flow\";"
            << exit(FatalIOError);
    }
    fileName dir(coeffs.get<fileName>("case", keyType::LITERAL));
    dir.expand();
    if (!dir.isAbsolute())
    {
        dir = here/dir;
    }
    dir.clean();
    if (!isDir(dir))
    {
        FatalIOErrorInFunction(coeffs)
            << "The flow case " << dir << " (keyword case) does not exist."
            << nl << "A relative path is taken from the fiber case " << here
            << "; run the flow case first, or correct the path"
            << exit(FatalIOError);
    }
    if (!isFile(dir/"system"/"controlDict"))
    {
        FatalIOErrorInFunction(coeffs)
            << "The flow case " << dir << " (keyword case) has no"
            << " system/controlDict: it is not an OpenFOAM case directory."
            << nl << "A relative path is taken from the fiber case " << here
            << exit(FatalIOError);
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
            << " (keyword case): run its solver first" << exit(FatalIOError);
    }
    if (!coeffs_.found("time", keyType::LITERAL))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword time missing in " << coeffs_.name() << ": latestTime"
            << " or one of the flow case's times: " << timeNames(times).c_str()
            << exit(FatalIOError);
    }

    ITstream& is = coeffs_.lookup("time", keyType::LITERAL);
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
            << "Its times: " << timeNames(times).c_str() << exit(FatalIOError);
    }
    FatalIOErrorInFunction(coeffs_)
        << "Keyword time: expected latestTime or a time value, found "
        << tok.info() << nl << "The flow case's times: "
        << timeNames(times).c_str()
        << exit(FatalIOError);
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
    makeSampler(level_->mesh(), caseDir_);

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


Foam::scalar Foam::flowProviderModels::frozen::matrixFraction
(
    const label celli
) const
{
    if (!level_->twoPhase())
    {
        return 1;
    }
    return level_->alpha1()[sampler_->flowCell(celli)];
}


Foam::scalar Foam::flowProviderModels::frozen::matrixFractionAt
(
    const point& x,
    const label celli,
    const scalar t,
    vector& gradAlpha
) const
{
    if (!twoPhase())
    {
        gradAlpha = Zero;
        return 1;
    }
    if (!alpha_.valid())
    {
        alpha_.reset
        (
            new matrixFractionField
            (
                level_->mesh(), level_->interp().perPoint()
            )
        );
        alpha_->update(level_->alpha1(), 0);
    }
    return alpha_->value(x, sampler_->sameMesh() ? celli : -1, gradAlpha);
}


// ************************************************************************* //
