/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberCloud.H"
#include "fvMesh.H"
#include "HashSet.H"
#include "MinMax.H"
#include "hydrodynamicsModel.H"
#include "flowProviderModel.H"
#include "integratorModel.H"
#include "bendingModel.H"
#include "state/FiberSet.H"
#include "integrate/FiberStepper.H"
#include "periodicShifts.H"
#include <algorithm>
#include <map>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::fiberCloud::defaultName("fiberCloud");


namespace
{
    fiberCore::Vector3 toEigen(const Foam::vector& v)
    {
        return fiberCore::Vector3(v.x(), v.y(), v.z());
    }

    Foam::vector toFoam(const fiberCore::Vector3& v)
    {
        return Foam::vector(v.x(), v.y(), v.z());
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberCloud::readProperties()
{
    properties_.reset
    (
        new IOdictionary
        (
            IOobject
            (
                name() + "Properties",
                mesh_.time().constant(),
                mesh_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            )
        )
    );
    const dictionary& dict = properties_();
    Info<< "Reading " << dict.name() << nl;

    const dictionary& mat = dict.subDict("material");
    // rho > 0: eta = rho nu must not vanish (singular chain system)
    rho_ = mat.getCheck<scalar>("rho", scalarMinMax(VSMALL, GREAT));
    E_ = mat.getCheck<scalar>("E", scalarMinMax::ge(0));
    sigmaU_ = mat.getCheck<scalar>("sigmaU", scalarMinMax::ge(0));
    Info<< "    material: rho " << rho_ << " kg/m^3, E " << E_
        << " Pa, sigmaU " << sigmaU_ << " Pa" << nl;

    hydrodynamics_ = hydrodynamicsModel::New(dict);
    flowProvider_ = flowProviderModel::New(dict, mesh_, rho_);
    integrator_ = integratorModel::New(dict);
    bending_ = bendingModel::New(dict);

    logInterval_ =
        dict.getCheckOrDefault<label>("logInterval", 100, labelMinMax::ge(1));
    orientationInterval_ = dict.getCheckOrDefault<label>
    (
        "orientationInterval", 0, labelMinMax::ge(0)
    );
    Info<< "    logInterval " << logInterval_ << ", orientationInterval "
        << orientationInterval_ << nl << endl;

    stepper_.reset
    (
        new fiberCore::FiberStepper
        (
            hydrodynamics_->core(),
            integrator_->settings(bending_->settings()),
            16
        )
    );
}


void Foam::fiberCloud::gather()
{
    // Group by fiberId (std::map: fibers in id order, deterministic)
    std::map<label, std::vector<fiberSegment*>> byId;
    for (fiberSegment& s : *this)
    {
        byId[s.fiberId()].push_back(&s);
    }

    auto fs = std::make_unique<fiberCore::FiberSet>();
    chains_.clear();
    chains_.reserve(byId.size());
    std::vector<fiberCore::Vector3> dirs;
    std::vector<double> lengths;
    for (auto& entry : byId)
    {
        std::vector<fiberSegment*>& chain = entry.second;
        std::sort
        (
            chain.begin(), chain.end(),
            [](const fiberSegment* a, const fiberSegment* b)
            {
                return a->segmentIndex() < b->segmentIndex();
            }
        );

        const scalar d = chain[0]->diameter();
        dirs.clear();
        lengths.clear();
        for (label i = 0; i < label(chain.size()); ++i)
        {
            const fiberSegment& s = *chain[i];
            if (s.segmentIndex() != i)
            {
                FatalErrorInFunction
                    << "Fiber " << entry.first << " of cloud " << name()
                    << ": segment indices must be 0.." << label(chain.size()) - 1
                    << ", found " << s.segmentIndex() << " at position " << i
                    << " (a missing or repeated segment)" << exit(FatalError);
            }
            if (s.diameter() != d)
            {
                FatalErrorInFunction
                    << "Fiber " << entry.first << " of cloud " << name()
                    << ": segment " << i << " has diameter " << s.diameter()
                    << ", segment 0 has " << d
                    << " (one diameter per fiber)" << exit(FatalError);
            }
            dirs.push_back(toEigen(s.direction()));
            lengths.push_back(s.length());
        }

        fiberCore::FiberMaterial m;
        m.d = d;
        m.E = E_;
        m.sigmaU = sigmaU_;
        fs->addFiber
        (
            toEigen(chain[0]->startHinge()), dirs, lengths, m, entry.first
        );
        chains_.push_back(chain);
    }

    // Carry the rates and the AB2 history over when the fibers are the
    // same as in the last gather
    bool same = fibers_ && fibers_->nFibers() == fs->nFibers();
    for (int f = 0; same && f < fs->nFibers(); ++f)
    {
        same = fibers_->id[f] == fs->id[f]
            && fibers_->nSegments(f) == fs->nSegments(f);
    }
    if (same)
    {
        fs->v = fibers_->v;
        fs->w = fibers_->w;
        fs->vHist = fibers_->vHist;
        fs->wHist = fibers_->wHist;
        fs->hasHistory = fibers_->hasHistory;
    }
    else if (fibers_)
    {
        Info<< "fiberCloud " << name() << ": the fibers changed, the"
            << " integration history starts afresh" << endl;
    }
    fibers_ = std::move(fs);
}


void Foam::fiberCloud::step(const scalar t0, const scalar dt)
{
    fiberCore::FiberSet& all = *fibers_;

    for (int f = 0; f < all.nFibers(); ++f)
    {
        const int N = all.nSegments(f);
        const int k0 = all.segBegin(f);
        const int h0 = all.hingeBegin(f);

        // One fiber at a time, so that the flow provider's point location
        // starts at this fiber's cell
        fiberCore::FiberSet one;
        one.addFiber
        (
            all.x[h0],
            std::vector<fiberCore::Vector3>(&all.p[k0], &all.p[k0] + N),
            std::vector<double>(&all.l[k0], &all.l[k0] + N),
            all.material[f],
            all.id[f]
        );
        std::copy_n(&all.v[k0], N, one.v.begin());
        std::copy_n(&all.w[k0], N, one.w.begin());
        std::copy_n(&all.vHist[k0], N, one.vHist.begin());
        std::copy_n(&all.wHist[k0], N, one.wHist.begin());
        one.hasHistory[0] = all.hasHistory[f];

        flowProvider_->setSeedCell(chains_[f][0]->cell());
        const fiberCore::SolveStatus st =
            stepper_->step(one, *flowProvider_, t0, dt);

        bool finite = st.ok();
        for (int i = 0; finite && i <= N; ++i)
        {
            finite = one.x[i].allFinite() && (i == N || one.p[i].allFinite());
        }
        if (!finite)
        {
            const fiberCore::FiberMaterial& m = all.material[f];
            FatalErrorInFunction
                << "Fiber " << all.id[f] << " (" << N << " segments, d "
                << m.d << " m) of cloud " << name() << ", step from time "
                << t0 << " by deltaT " << dt << ": "
                << (st.ok() ? "non-finite hinge positions or directions"
                    : st.message())
                << " (info " << st.info << ", constraint residual "
                << st.constraintResidual << ", balance residual "
                << st.balanceResidual << ")" << nl
                << "Suspect parameter: ";
            if (st.code == fiberCore::SolveCode::singular)
            {
                FatalError
                    << "the viscosity eta = rho nu (material rho " << rho_
                    << ", the flow's nu) or the diameter d";
            }
            else if (st.code == fiberCore::SolveCode::residual)
            {
                FatalError
                    << "integrator residualTol, or deltaT too large for the"
                    << " bending stiffness E " << E_;
            }
            else
            {
                FatalError
                    << "deltaT " << dt << " too large for the bending"
                    << " stiffness E " << E_ << " (use implicit bending),"
                    << " or a non-finite flow sample (flowProvider)";
            }
            FatalError << exit(FatalError);
        }

        std::copy_n(one.x.begin(), N + 1, &all.x[h0]);
        std::copy_n(one.p.begin(), N, &all.p[k0]);
        std::copy_n(one.v.begin(), N, &all.v[k0]);
        std::copy_n(one.w.begin(), N, &all.w[k0]);
        std::copy_n(one.vHist.begin(), N, &all.vHist[k0]);
        std::copy_n(one.wHist.begin(), N, &all.wHist[k0]);
        all.hasHistory[f] = one.hasHistory[0];
    }
}


void Foam::fiberCloud::scatter(const scalar t)
{
    const fiberCore::FiberSet& all = *fibers_;

    for (int f = 0; f < all.nFibers(); ++f)
    {
        const int k0 = all.segBegin(f);
        const int h0 = all.hingeBegin(f);
        const std::vector<fiberSegment*>& chain = chains_[f];
        for (label i = 0; i < label(chain.size()); ++i)
        {
            fiberSegment& s = *chain[i];
            const vector p(toFoam(all.p[k0 + i]));
            const point c
            (
                toFoam(all.x[h0 + i]) + 0.5*all.l[k0 + i]*p
            );
            s.direction() = p;

            // Through the internal faces to the new centre
            s.track(c - s.position(), 0);
            if
            (
                s.onBoundaryFace()
             && magSqr(s.position() - c) > sqr(1e-9*s.length())
            )
            {
                // Stopped on a boundary face short of the centre: through
                // a cyclic pair (shift it back in) or out of the domain
                point target = c;
                label celli = mesh_.findCell(c);
                for (const vector& shift : shifts_)
                {
                    if (celli >= 0)
                    {
                        break;
                    }
                    celli = mesh_.findCell(c + shift);
                    target = c + shift;
                }
                if (celli < 0)
                {
                    FatalErrorInFunction
                        << "Segment " << i << " of fiber " << all.id[f]
                        << " of cloud " << name() << " left the mesh at time "
                        << t << ": centre " << c << nl
                        << "Walls do not act on fibers in this build: keep"
                        << " the fibers away from the walls" << nl
                        << exit(FatalError);
                }
                s.relocate(target, celli);
            }
        }
    }
}


Foam::scalar Foam::fiberCloud::maxHingeAngle() const
{
    scalar a = 0;
    const fiberCore::FiberSet& all = *fibers_;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        for (int h = 1; h < all.nSegments(f); ++h)
        {
            a = max(a, all.hingeAngle(f, h));
        }
    }
    return a;
}


void Foam::fiberCloud::writeOrientations(const scalar t)
{
    if (!Pstream::master())
    {
        return;
    }
    if (!orientationFile_)
    {
        const fileName dir
        (
            mesh_.time().globalPath()/"postProcessing"/name()
           /mesh_.time().timeName(mesh_.time().startTime().value())
        );
        mkDir(dir);
        orientationFile_.reset(new OFstream(dir/"orientations.dat"));
        orientationFile_()
            << "# time fiberId nSegments ex ey ez p0x p0y p0z maxHingeAngle"
            << " cx cy cz" << nl
            << "# e: unit end-to-end vector (last hinge - first hinge),"
            << " p0: direction of segment 0, angle [rad], c: centre of"
            << " mass [m] (of the unwrapped chain, from segment 0's"
            << " particle)" << nl;
        orientationFile_().precision(12);
    }
    OFstream& os = orientationFile_();
    const fiberCore::FiberSet& all = *fibers_;
    for (int f = 0; f < all.nFibers(); ++f)
    {
        const int N = all.nSegments(f);
        const int h0 = all.hingeBegin(f);
        const fiberCore::Vector3 e = (all.x[h0 + N] - all.x[h0]).normalized();
        const fiberCore::Vector3& p0 = all.p[all.segBegin(f)];
        scalar a = 0;
        for (int h = 1; h < N; ++h)
        {
            a = max(a, all.hingeAngle(f, h));
        }
        fiberCore::Vector3 c = fiberCore::Vector3::Zero();
        for (int i = 0; i < N; ++i)
        {
            const int k = all.segBegin(f) + i;
            c += all.l[k]*(all.x[h0 + i] + 0.5*all.l[k]*all.p[k]);
        }
        c /= all.contourLength(f);
        os  << t << ' ' << all.id[f] << ' ' << N << ' '
            << e.x() << ' ' << e.y() << ' ' << e.z() << ' '
            << p0.x() << ' ' << p0.y() << ' ' << p0.z() << ' ' << a << ' '
            << c.x() << ' ' << c.y() << ' ' << c.z() << nl;
    }
    os.flush();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberCloud::fiberCloud
(
    const fvMesh& mesh,
    const word& cloudName,
    const bool readFields,
    const bool dynamics
)
:
    // No class check on the positions header: decomposePar and
    // reconstructPar write it as Cloud<passiveParticle> (as for OpenFOAM's
    // own clouds, which read with checkClass false)
    Cloud<fiberSegment>(mesh, cloudName, false),
    mesh_(mesh),
    rho_(0),
    E_(0),
    sigmaU_(0),
    logInterval_(100),
    orientationInterval_(0),
    nSteps_(0),
    lastLog_(std::chrono::steady_clock::now())
{
    if (readFields)
    {
        fiberSegment::readFields(*this);
    }
    else
    {
        // A fresh cloud: forget any positions found on disk
        clear();
    }

    if (dynamics)
    {
        readProperties();
        shifts_ = periodicShifts(mesh_);
        if (shifts_.size())
        {
            Info<< "fiberCloud " << name() << ": periodic translations "
                << shifts_ << nl << endl;
        }
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::fiberCloud::~fiberCloud()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fiberCloud::addSegment
(
    const point& centre,
    const label fiberId,
    const label segmentIndex,
    const vector& direction,
    const scalar length,
    const scalar diameter
)
{
    const label celli = mesh_.findCell(centre);
    if (celli < 0)
    {
        return false;
    }

    addParticle
    (
        new fiberSegment
        (
            mesh_, centre, celli, fiberId, segmentIndex,
            direction, length, diameter
        )
    );
    return true;
}


Foam::label Foam::fiberCloud::nFibers() const
{
    labelHashSet ids;
    for (const fiberSegment& p : *this)
    {
        ids.insert(p.fiberId());
    }

    // Fibers are gathered on one processor for their solve, so a fiber is
    // counted once per processor holding part of it; reduce the union
    labelList all(ids.toc());
    Pstream::combineGather(all, ListOps::uniqueEqOp<label>());
    Pstream::combineScatter(all);
    return all.size();
}


Foam::scalar Foam::fiberCloud::totalLength() const
{
    scalar sum = 0;
    for (const fiberSegment& p : *this)
    {
        sum += p.length();
    }
    return returnReduce(sum, sumOp<scalar>());
}


void Foam::fiberCloud::evolve()
{
    if (!stepper_)
    {
        FatalErrorInFunction
            << "Cloud " << name() << " was constructed without dynamics"
            << abort(FatalError);
    }

    const Time& runTime = mesh_.time();
    const scalar dt = runTime.deltaTValue();
    const scalar t0 = runTime.value() - dt;

    gather();
    if (nSteps_ == 0 && orientationInterval_ > 0)
    {
        writeOrientations(t0);
    }
    step(t0, dt);
    scatter(runTime.value());
    ++nSteps_;

    if (orientationInterval_ > 0 && nSteps_ % orientationInterval_ == 0)
    {
        writeOrientations(runTime.value());
    }
    if (nSteps_ % logInterval_ == 0)
    {
        const auto now = std::chrono::steady_clock::now();
        const scalar wall =
            std::chrono::duration<double>(now - lastLog_).count()
           /logInterval_;
        lastLog_ = now;
        Info<< "fiberCloud " << name() << ": time " << runTime.timeName()
            << ", fibers " << fibers_->nFibers()
            << ", segments " << fibers_->nSegments()
            << ", max hinge angle " << maxHingeAngle() << " rad"
            << ", wall time per step " << wall << " s";
        if (flowProvider_->nOutside())
        {
            Info<< ", flow samples outside the domain so far "
                << flowProvider_->nOutside();
        }
        Info<< endl;
    }
}


// ************************************************************************* //
