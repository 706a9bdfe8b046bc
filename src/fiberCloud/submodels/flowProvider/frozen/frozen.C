/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "frozen.H"
#include "addToRunTimeSelectionTable.H"
#include "OSspecific.H"
#include "flowCaseParts.H"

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


const Foam::matrixFractionField&
Foam::flowProviderModels::frozen::alpha() const
{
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
    return alpha_();
}


void Foam::flowProviderModels::frozen::checkPartTime(const instant& t) const
{
    // time latestTime on the parts while the undecomposed case holds a
    // later time (decomposePar writes only the start time by default):
    // the parts' time is not the flow meant
    ITstream& is = coeffs_.lookup("time", keyType::LITERAL);
    const token tok(is);
    if (!tok.isWord())
    {
        return;
    }
    for (const instant& i : TimePaths::findTimes(caseDir_, "constant"))
    {
        if (i.name() != "constant" && i.value() > t.value())
        {
            FatalIOErrorInFunction(coeffs_)
                << "time latestTime of the decomposed flow case " << caseDir_
                << " (keyword case): its parts' latest time is " << t.name()
                << ", its undecomposed case has the later time " << i.name()
                << " (decomposePar writes the start time only, unless told)."
                << nl << "Decompose that time (decomposePar -latestTime -case "
                << caseDir_ << "), or name the time (keyword time)"
                << exit(FatalIOError);
        }
    }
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
    const word part(flowCaseParts::part(coeffs_, caseDir_));
    if (!part.empty())
    {
        // (the parts' counts were checked by fiberParallel::checkFlowCase)
        flowCaseParts::checkNoFiberAcross(coeffs_, caseDir_, mesh);
    }
    level_.reset(new flowLevel(caseDir_, UName, rho_, coeffs_, part));
    const instant t(flowTime(level_->times()));
    if (!part.empty())
    {
        checkPartTime(t);
    }
    Info<< "        case " << caseDir_ << ", time " << t.name()
        << ", field " << UName << endl;
    level_->load(t);
    if (!part.empty())
    {
        // What a sample may make on first use and that exchanges
        // processor-face data with the neighbours: made here, on every
        // processor, not inside one processor's fiber step
        const fvMesh& fm = level_->mesh();
        (void)fm.tetBasePtIs();
        (void)fm.geometricD();
        (void)fm.solutionD();
        (void)fm.globalData();
        (void)fm.C();       // (its processor patch values are exchanged)
        (void)fm.Cf();
        (void)fm.Sf();
        (void)fm.magSf();
        (void)fm.V();
    }
    makeSampler(level_->mesh(), caseDir_);
    if (!part.empty())
    {
        flowCaseParts::checkSameCells
        (
            coeffs_, caseDir_, sampler_->sameMesh(), level_->mesh(), mesh
        );
    }

    const volScalarField& eta = level_->eta();
    const string path(samplePath(part));
    if (!part.empty() && level_->twoPhase())
    {
        // Its point interpolation exchanges processor-boundary values:
        // made here, on every processor, not at a first use on some
        alpha();
    }
    Info<< "        flow mesh "
        << (part.empty() ? level_->mesh().nCells()
          : returnReduce(level_->mesh().nCells(), sumOp<label>()))
        << " cells, " << path.c_str()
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
    return alpha().value(x, sampler_->hintCell(celli), gradAlpha);
}


// ************************************************************************* //
