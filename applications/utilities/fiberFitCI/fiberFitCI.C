/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    fiberFitCI

Group
    grpPostProcessingUtilities

Description
    Fits the Folgar-Tucker interaction coefficient C_I along fluid
    pathlines through control volumes of a fiber run (issue 10, section 4;
    docs/model.md "Folgar-Tucker and the C_I fit"). Run in the fiber case;
    reads system/fiberFitCIDict, the written clouds and the flow of the
    case's constant/fiberCloudProperties (flowProvider frozen, analytic or
    timeSeries, sampled through the cloud's own provider; live has no
    flow case and stops).

    Per control volume (a box or a cellZone):
    1. start: the first written time t0 (>= startTime) at which at least
       minFibers fiber centres lie in the volume (a fiber's centre: the
       length-weighted mean of its segment centres; segments parked beyond
       an outlet or a wall left out); the pathline starts at the
       length-weighted centroid of those centres;
    2. the pathline x(t): classical RK4 through the provider's velocity u,
       equal steps no longer than deltaT between consecutive written
       times (fourth order for a smooth u; a frozen flow's pathline is its
       streamline); it ends where it leaves the mesh;
    3. at each written time t_k: the fibers whose centre lies within radius
       of x(t_k) (the fibers near the pathline); they end at the first
       written time at which the pathline lies outside the volume
       (stopOnExit true, the default: the pathline's part through the
       volume) or has fewer than minFibers fibers near it; A_k = sum l_s p_s p_s /
       sum l_s over their segments (the segment-length weighting of
       fiberPostProcess);
    4. gradU along the pathline, at every RK4 node: the provider's when it
       gives one (analytic, cellCentreGradient), else central differences
       of u over +-delta (1 % of the mean cell size) in the mesh's solution
       directions (an empty direction of a 2-D mesh gets none); linear in
       time between nodes for the Folgar-Tucker integration;
    5. Folgar-Tucker from A_0 at t0 (3-D, or the planar form 2 C_I gdot
       (P - 2A) when the mesh has exactly one empty direction, normal to
       it), closure quadratic | hybrid | closureFree (the orientation
       distribution itself: BrownianOrientation, started from the sampled
       segments' own orientations at t0, `replicas` members each, fixed
       seed); the shape factor lambda from the effective aspect ratio
       (aspectRatio, or per fiber from L/d by the cloud's hydrodynamics
       model: beadChain re = sqrt((N_b^2 + 1)/2), N_b = max(1, round(L/d)),
       whose Jeffery period it has exactly; slenderBody Cox's
       re = 1.24 rp/sqrt(ln rp); lambda = (re^2 - 1)/(re^2 + 1) averaged
       over the fibers at t0 weighted by length);
    6. the least-squares fit of C_I in [0, CImax] on A_k
       (FolgarTucker::fitCI), and the noise floor ciFloor
       (FolgarTucker::noiseFloor): the smallest C_I at which the model
       departs from its C_I = 0 solution by 2 sqrt(S(0)); a fitted C_I
       below it cannot be told from the data's departure from the C_I = 0
       model (S(0)), whatever its cause (sampling, the fibers' rotation law
       against Jeffery's, the closure).

    Output in postProcessing/fiberFitCI/:
    - <name>.csv: per written time t_k, the pathline point, the fiber count,
      the fibers' A_ij and the fitted Folgar-Tucker A_ij;
    - summary.csv: per control volume C_I, S(C_I), S(0), the slope
      ||s(0)|| = ||dA/dC_I|| at 0, ciFloor,
      the closure, lambda and the effective aspect ratio, the strain
      int gdot dt along the sampled pathline, t0, t1, the
      sample count and the fewest/most fibers;
    - with plots true: <name>.png, A_ij along the pathline (fibers against
      Folgar-Tucker), drawn by plotFitCI.py (/usr/bin/python3) next to
      this source.

Usage
    fiberFitCI [-case dir] [-dict file]

    system/fiberFitCIDict:
    \verbatim
    cloud           fiberCloud;     // optional
    closure         closureFree;    // quadratic | hybrid | closureFree
    CImax           0.05;           // optional (0.1)
    deltaT          1e-5;           // pathline and Folgar-Tucker step [s]
    minFibers       3;              // optional (3)
    aspectRatio     auto;           // optional: auto or the effective rp
    closureFreeCoeffs { replicas 32; seed 1; }  // optional
    plots           true;           // optional (false)
    controlVolumes
    {
        upstream
        {
            type    box;            // box | cellZone
            min     (-3e-3 -0.3e-3 -1);
            max     (-2e-3  0.3e-3  1);
            radius  0.5e-3;         // [m], fibers near the pathline
            startTime 0;            // optional (0)
            stopOnExit true;        // optional (true): samples in the volume
        }
        gate
        {
            type    cellZone;
            zone    gate;
            radius  0.5e-3;
        }
    }
    \endverbatim
    A box's bounds count only in the mesh's solution directions (in 2-D
    the empty direction is unbounded). Serial runs only.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fiberCloud.H"
#include "flowProviderModel.H"
#include "OFstream.H"
#include "coreVectors.H"
#include "orientation/FolgarTucker.H"
#include "orientation/BrownianOrientation.H"

#include <algorithm>
#include <limits>
#include <map>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using fiberCore::Matrix3;
using fiberCore::Vector3;
namespace FT = fiberCore::FolgarTucker;
namespace BO = fiberCore::BrownianOrientation;

const int fullPrecision = std::numeric_limits<scalar>::max_digits10;

const char* const comps[6] = {"xx", "xy", "xz", "yy", "yz", "zz"};
const int compI[6] = {0, 0, 0, 1, 1, 2};
const int compJ[6] = {0, 1, 2, 1, 2, 2};


//- One fiber at one written time
struct fiberSample
{
    label id = -1;
    point centre = Zero;
    scalar length = 0;
    scalar diameter = 0;
    std::vector<Vector3> p;
    std::vector<double> l;
};


//- The fibers of one written time
struct cloudTime
{
    scalar t;
    word name;
    std::vector<fiberSample> fibers;
};


//- A control volume of the dictionary
struct controlVolume
{
    word name;
    word type;
    boundBox box;
    boolList inZone;
    scalar radius = 0;
    scalar startTime = 0;
    bool stopOnExit = true;
};


//- What one control volume gave
struct fitOutput
{
    word name;
    bool ok = false;
    word reason;
    std::vector<scalar> t;
    std::vector<point> x;
    std::vector<label> n;
    std::vector<Matrix3> Afib;
    std::vector<Matrix3> Aft;
    scalar lambda = 0;
    scalar re = 0;
    FT::FitResult fit;
    scalar S0 = 0;
    scalar s0 = 0;
    scalar ciFloor = 0;
    //- Accumulated strain int gdot dt along the pathline's samples
    scalar strain = 0;
};


//- The fibers of a cloud, grouped by fiberId (parked segments left out)
std::vector<fiberSample> readFibers(const fiberCloud& cloud)
{
    std::map<label, fiberSample> byId;
    for (const fiberSegment& seg : cloud)
    {
        if (seg.status() >= fiberCloud::statusOutlet)
        {
            continue;
        }
        fiberSample& f = byId[seg.fiberId()];
        f.id = seg.fiberId();
        f.centre += seg.length()*seg.position();
        f.length += seg.length();
        f.diameter = seg.diameter();
        f.p.push_back(toEigen(seg.direction()));
        f.l.push_back(seg.length());
    }
    std::vector<fiberSample> out;
    for (auto& kv : byId)
    {
        kv.second.centre /= kv.second.length;
        out.push_back(kv.second);
    }
    return out;
}


//- A = sum l p p / sum l over the segments of the fibers idx
Matrix3 orientationOf
(
    const std::vector<fiberSample>& fibers,
    const std::vector<label>& idx
)
{
    Matrix3 A = Matrix3::Zero();
    double w = 0;
    for (const label i : idx)
    {
        const fiberSample& f = fibers[i];
        for (std::size_t s = 0; s < f.p.size(); ++s)
        {
            A += f.l[s]*(f.p[s]*f.p[s].transpose());
            w += f.l[s];
        }
    }
    return w > 0 ? Matrix3(A/w) : A;
}


//- Point pt in the box, in the solution directions only
bool inBox(const boundBox& b, const point& pt, const Vector<label>& solD)
{
    for (direction d = 0; d < 3; ++d)
    {
        if (solD[d] == 1 && (pt[d] < b.min()[d] || pt[d] > b.max()[d]))
        {
            return false;
        }
    }
    return true;
}


bool inVolume(const controlVolume& cv, const point& pt, const fvMesh& mesh)
{
    if (cv.type == "box")
    {
        return inBox(cv.box, pt, mesh.solutionD());
    }
    const label celli = mesh.findCell(pt);
    return celli >= 0 && cv.inZone[celli];
}


//- The control volumes of the dictionary (FatalIOError on bad input)
List<controlVolume> readVolumes(const dictionary& dict, const fvMesh& mesh)
{
    const dictionary& cvs = dict.subDict("controlVolumes");
    DynamicList<controlVolume> out;
    for (const entry& e : cvs)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(cvs)
                << "Entry " << e.keyword() << " of " << cvs.name()
                << " is not a dictionary: a control volume is"
                << " { type box; min (..); max (..); radius r; } or"
                << " { type cellZone; zone name; radius r; }"
                << exit(FatalIOError);
        }
        const dictionary& d = e.dict();
        controlVolume cv;
        cv.name = e.keyword();
        cv.type = d.get<word>("type");
        cv.radius = d.get<scalar>("radius");
        cv.startTime = d.getOrDefault<scalar>("startTime", 0);
        cv.stopOnExit = d.getOrDefault<bool>("stopOnExit", true);
        if (!(cv.radius > 0))
        {
            FatalIOErrorInFunction(d)
                << "Keyword radius " << cv.radius << " in " << d.name()
                << ": expected a distance > 0 [m]" << exit(FatalIOError);
        }
        if (cv.type == "box")
        {
            cv.box = boundBox(d.get<point>("min"), d.get<point>("max"));
            for (direction k = 0; k < 3; ++k)
            {
                if (mesh.solutionD()[k] == 1 && !(cv.box.max()[k] > cv.box.min()[k]))
                {
                    FatalIOErrorInFunction(d)
                        << "Keywords min " << cv.box.min() << " and max "
                        << cv.box.max() << " in " << d.name() << ": max must"
                        << " exceed min in every solution direction"
                        << exit(FatalIOError);
                }
            }
        }
        else if (cv.type == "cellZone")
        {
            const word zone(d.get<word>("zone"));
            const label zi = mesh.cellZones().findZoneID(zone);
            if (zi < 0)
            {
                FatalIOErrorInFunction(d)
                    << "Keyword zone " << zone << " in " << d.name()
                    << ": no such cellZone; the mesh has "
                    << mesh.cellZones().names() << exit(FatalIOError);
            }
            cv.inZone.setSize(mesh.nCells(), false);
            UIndirectList<bool>(cv.inZone, mesh.cellZones()[zi]) = true;
        }
        else
        {
            FatalIOErrorInFunction(d)
                << "Keyword type " << cv.type << " in " << d.name()
                << ": expected box or cellZone" << exit(FatalIOError);
        }
        out.append(cv);
    }
    if (out.empty())
    {
        FatalIOErrorInFunction(cvs)
            << "Keyword controlVolumes in " << dict.name() << " holds no"
            << " control volume" << exit(FatalIOError);
    }
    return List<controlVolume>(std::move(out));
}


//- The flow along the pathline: u and gradU at a point
class pathlineFlow
{
    const flowProviderModel& flow_;
    const fvMesh& mesh_;
    scalar delta_;
    Vector<label> solD_;

public:

    pathlineFlow(const flowProviderModel& flow, const fvMesh& mesh)
    :
        flow_(flow),
        mesh_(mesh),
        solD_(mesh.solutionD())
    {
        const label nD = mesh.nSolutionD();
        scalar V = gSum(mesh.V());
        const vector span(mesh.bounds().span());
        for (direction d = 0; d < 3; ++d)
        {
            if (solD_[d] != 1)
            {
                V /= span[d];
            }
        }
        delta_ = 0.01*std::pow(V/mesh.nCells(), 1.0/max(nD, label(1)));
    }

    scalar delta() const
    {
        return delta_;
    }

    Vector3 u(const Vector3& x, const scalar t) const
    {
        fiberCore::FlowSample s;
        flow_.sample(&x, 1, t, &s);
        return s.u;
    }

    Matrix3 gradU(const Vector3& x, const scalar t) const
    {
        fiberCore::FlowSample s;
        flow_.sample(&x, 1, t, &s);
        if (s.hasGradU)
        {
            return s.gradU;
        }
        Matrix3 L = Matrix3::Zero();
        for (direction d = 0; d < 3; ++d)
        {
            if (solD_[d] != 1)
            {
                continue;
            }
            Vector3 e = Vector3::Zero();
            e(d) = delta_;
            L.col(d) = (u(x + e, t) - u(x - e, t))/(2*delta_);
        }
        return L;
    }

    bool inside(const Vector3& x) const
    {
        return mesh_.findCell(toFoam(x)) >= 0;
    }
};


//- The pathline's nodes: times, points and gradU
struct pathline
{
    std::vector<double> t;
    std::vector<Vector3> x;
    std::vector<Matrix3> L;

    //- gradU at time s, linear between nodes (clamped at the ends)
    Matrix3 gradU(const double s) const
    {
        if (s <= t.front())
        {
            return L.front();
        }
        if (s >= t.back())
        {
            return L.back();
        }
        const auto it = std::upper_bound(t.begin(), t.end(), s);
        const std::size_t j = std::size_t(it - t.begin());
        const double w = (s - t[j - 1])/(t[j] - t[j - 1]);
        return (1 - w)*L[j - 1] + w*L[j];
    }
};


//- Advance the pathline from its last node to time t1 by RK4 in equal
//  steps <= deltaT; false when it leaves the mesh
bool advance
(
    pathline& pl,
    const pathlineFlow& flow,
    const scalar t1,
    const scalar deltaT
)
{
    const double t0 = pl.t.back();
    const int n = max(1, int(std::ceil((t1 - t0)/deltaT - 1e-9)));
    const double h = (t1 - t0)/n;
    Vector3 x = pl.x.back();
    for (int i = 0; i < n; ++i)
    {
        const double t = t0 + i*h;
        const Vector3 k1 = flow.u(x, t);
        const Vector3 k2 = flow.u(x + 0.5*h*k1, t + 0.5*h);
        const Vector3 k3 = flow.u(x + 0.5*h*k2, t + 0.5*h);
        const Vector3 k4 = flow.u(x + h*k3, t + h);
        x += (h/6.0)*(k1 + 2*k2 + 2*k3 + k4);
        if (!flow.inside(x))
        {
            return false;
        }
        const double tn = (i + 1 == n) ? double(t1) : t + h;
        pl.t.push_back(tn);
        pl.x.push_back(x);
        pl.L.push_back(flow.gradU(x, tn));
    }
    return true;
}


//- Indices of the fibers whose centre lies within r of x
std::vector<label> fibersNear
(
    const std::vector<fiberSample>& fibers,
    const point& x,
    const scalar r
)
{
    std::vector<label> idx;
    for (std::size_t i = 0; i < fibers.size(); ++i)
    {
        if (mag(fibers[i].centre - x) <= r)
        {
            idx.push_back(label(i));
        }
    }
    return idx;
}


//- The settings of the fit (from the dictionary)
struct fitSettings
{
    word closure;
    scalar CImax;
    scalar deltaT;
    label minFibers;
    scalar aspectRatio;     // <= 0: auto
    word hydrodynamics;
    label replicas;
    label seed;
    Vector3 planeNormal;
};


//- Effective aspect ratio re of a fiber (stated rule, see Description)
scalar effectiveAspectRatio(const fiberSample& f, const fitSettings& s)
{
    if (s.aspectRatio > 0)
    {
        return s.aspectRatio;
    }
    const scalar rp = f.length/f.diameter;
    if (s.hydrodynamics == "slenderBody")
    {
        return 1.24*rp/std::sqrt(std::log(max(rp, 1.0 + SMALL)));
    }
    const scalar Nb = max(1.0, std::round(rp));
    return std::sqrt((Nb*Nb + 1)/2);
}


//- The model of A(t_k; C_I) for the closure
FT::OrientationModel makeModel
(
    const fitSettings& s,
    const pathline& pl,
    const std::vector<fiberSample>& fibers0,
    const std::vector<label>& idx0,
    const Matrix3& A0,
    const double t0,
    const std::vector<double>& times,
    const double lambda
)
{
    const FT::VelocityGradient L = [&pl](double t) { return pl.gradU(t); };
    if (s.closure == "closureFree")
    {
        std::vector<Vector3> p0;
        std::vector<double> w;
        for (const label i : idx0)
        {
            p0.insert(p0.end(), fibers0[i].p.begin(), fibers0[i].p.end());
            w.insert(w.end(), fibers0[i].l.begin(), fibers0[i].l.end());
        }
        BO::Options o;
        o.lambda = lambda;
        o.planeNormal = s.planeNormal;
        o.replicas = s.replicas;
        o.maxStep = s.deltaT;
        o.seed = std::uint64_t(s.seed);
        return BO::model(p0, w, L, t0, times, o);
    }
    const FT::Closure c =
        s.closure == "quadratic" ? FT::Closure::quadratic : FT::Closure::hybrid;
    const int nSteps =
        max(1, int(std::ceil((times.back() - t0)/s.deltaT - 1e-9)));
    const Vector3 n = s.planeNormal;
    return [=](double CI)
    {
        return FT::integrate(A0, L, t0, times.back(), nSteps, CI, lambda, c,
            times, n);
    };
}


//- The first written time (>= startTime) with >= minFibers centres in cv
label startIndex
(
    const controlVolume& cv,
    const std::vector<cloudTime>& clouds,
    const fvMesh& mesh,
    const fitSettings& s,
    point& seed
)
{
    for (std::size_t k = 0; k < clouds.size(); ++k)
    {
        if (clouds[k].t < cv.startTime - SMALL)
        {
            continue;
        }
        point c = Zero;
        scalar w = 0;
        label n = 0;
        for (const fiberSample& f : clouds[k].fibers)
        {
            if (inVolume(cv, f.centre, mesh))
            {
                c += f.length*f.centre;
                w += f.length;
                ++n;
            }
        }
        if (n >= s.minFibers)
        {
            seed = c/w;
            return label(k);
        }
    }
    return -1;
}


//- Follow the pathline of cv, sample the fibers, fit C_I
fitOutput fitVolume
(
    const controlVolume& cv,
    const std::vector<cloudTime>& clouds,
    const fvMesh& mesh,
    const pathlineFlow& flow,
    const fitSettings& s
)
{
    fitOutput out;
    out.name = cv.name;
    point seed;
    const label k0 = startIndex(cv, clouds, mesh, s, seed);
    if (k0 < 0)
    {
        out.reason = "fewer than minFibers fiber centres in it at every time";
        return out;
    }
    pathline pl;
    pl.t.push_back(clouds[k0].t);
    pl.x.push_back(toEigen(seed));
    pl.L.push_back(flow.gradU(toEigen(seed), clouds[k0].t));

    const std::vector<label> idx0 = fibersNear(clouds[k0].fibers, seed, cv.radius);
    if (label(idx0.size()) < s.minFibers)
    {
        out.reason =
            "at t0 = " + Foam::name(clouds[k0].t) + " only "
          + Foam::name(label(idx0.size())) + " fiber centres lie within"
            " radius of the pathline's start (minFibers "
          + Foam::name(s.minFibers) + ")";
        return out;
    }
    out.t.push_back(clouds[k0].t);
    out.x.push_back(seed);
    out.n.push_back(idx0.size());
    out.Afib.push_back(orientationOf(clouds[k0].fibers, idx0));
    for (std::size_t k = k0 + 1; k < clouds.size(); ++k)
    {
        if (!advance(pl, flow, clouds[k].t, s.deltaT))
        {
            Info<< "    " << cv.name << ": the pathline leaves the mesh after t = "
                << pl.t.back() << endl;
            break;
        }
        const point x(toFoam(pl.x.back()));
        if (cv.stopOnExit && !inVolume(cv, x, mesh))
        {
            Info<< "    " << cv.name << ": the pathline leaves the control"
                << " volume before t = " << clouds[k].t << " (stopOnExit):"
                << " the samples end" << endl;
            break;
        }
        const std::vector<label> idx = fibersNear(clouds[k].fibers, x, cv.radius);
        if (label(idx.size()) < s.minFibers)
        {
            Info<< "    " << cv.name << ": " << idx.size() << " fibers near"
                << " the pathline at t = " << clouds[k].t << " (minFibers "
                << s.minFibers << "): the samples end" << endl;
            break;
        }
        out.t.push_back(clouds[k].t);
        out.x.push_back(x);
        out.n.push_back(idx.size());
        out.Afib.push_back(orientationOf(clouds[k].fibers, idx));
    }
    if (out.t.size() < 2)
    {
        out.reason = "fewer than two samples along the pathline";
        return out;
    }

    // lambda: length-weighted over the fibers at t0
    scalar wl = 0, lw = 0, rw = 0;
    for (const label i : idx0)
    {
        const fiberSample& f = clouds[k0].fibers[i];
        const scalar re = effectiveAspectRatio(f, s);
        lw += f.length*FT::shapeFactor(re);
        rw += f.length*re;
        wl += f.length;
    }
    out.lambda = lw/wl;
    out.re = rw/wl;
    for (std::size_t j = 1; j < pl.t.size() && pl.t[j] <= out.t.back(); ++j)
    {
        out.strain += 0.5*(pl.t[j] - pl.t[j - 1])
           *(
                BO::shearRate(pl.L[j - 1], s.planeNormal)
              + BO::shearRate(pl.L[j], s.planeNormal)
            );
    }

    const std::vector<double> times(out.t.begin() + 1, out.t.end());
    const std::vector<Matrix3> data(out.Afib.begin() + 1, out.Afib.end());
    const FT::OrientationModel model = makeModel
    (
        s, pl, clouds[k0].fibers, idx0, out.Afib[0], out.t[0], times, out.lambda
    );
    const double relTol = s.closure == "closureFree" ? 1e-4 : 1e-7;
    out.fit = FT::fitCI(data, model, s.CImax, relTol, 10);
    out.S0 = FT::squaredResidual(model(0), data);
    out.s0 = FT::sensitivity(model, 0, 1e-5*s.CImax);
    out.ciFloor = FT::noiseFloor(model, out.S0, s.CImax);
    out.Aft.push_back(out.Afib[0]);
    const std::vector<Matrix3> best = model(out.fit.CI);
    out.Aft.insert(out.Aft.end(), best.begin(), best.end());
    out.ok = true;
    return out;
}


void writeVolume(const fileName& dir, const fitOutput& o, const word& closure)
{
    OFstream os(dir/o.name + ".csv");
    os.precision(fullPrecision);
    os  << "# fiberFitCI: control volume " << o.name << ", closure " << closure
        << ", C_I " << o.fit.CI << ", lambda " << o.lambda << nl
        << "t,x,y,z,nFibers";
    for (const char* c : comps)
    {
        os  << ",fiberA" << c;
    }
    for (const char* c : comps)
    {
        os  << ",ftA" << c;
    }
    os  << nl;
    for (std::size_t k = 0; k < o.t.size(); ++k)
    {
        os  << o.t[k] << ',' << o.x[k].x() << ',' << o.x[k].y() << ','
            << o.x[k].z() << ',' << o.n[k];
        for (int c = 0; c < 6; ++c)
        {
            os  << ',' << o.Afib[k](compI[c], compJ[c]);
        }
        for (int c = 0; c < 6; ++c)
        {
            os  << ',' << o.Aft[k](compI[c], compJ[c]);
        }
        os  << nl;
    }
}


void writeSummary
(
    const fileName& dir,
    const List<fitOutput>& outs,
    const fitSettings& s
)
{
    OFstream os(dir/"summary.csv");
    os.precision(fullPrecision);
    os  << "# fiberFitCI: C_I per control volume; S0 = S(C_I = 0), s0 ="
        << " ||dA/dC_I|| at 0, ciFloor: the smallest C_I with"
        << " ||A(C_I) - A(0)|| = 2 sqrt(S0)" << nl
        << "name,closure,planar,CI,residual,S0,s0,ciFloor,lambda,"
        << "aspectRatio,strain,t0,t1,nSamples,minFibers,maxFibers,status"
        << nl;
    for (const fitOutput& o : outs)
    {
        label nMin = labelMax, nMax = 0;
        for (const label n : o.n)
        {
            nMin = min(nMin, n);
            nMax = max(nMax, n);
        }
        if (o.n.empty())
        {
            nMin = 0;
        }
        os  << o.name << ',' << s.closure << ','
            << (s.planeNormal.squaredNorm() > 0 ? "true" : "false") << ','
            << o.fit.CI << ',' << o.fit.residual << ',' << o.S0 << ','
            << o.s0 << ',' << o.ciFloor << ',' << o.lambda << ',' << o.re
            << ',' << o.strain << ',' << (o.t.empty() ? 0 : o.t.front()) << ','
            << (o.t.empty() ? 0 : o.t.back()) << ',' << o.t.size() << ','
            << nMin << ',' << nMax << ','
            << (o.ok ? word("fitted") : word("skipped")) << nl;
    }
}


//- The settings of the dictionary, checked
fitSettings readSettings
(
    const dictionary& dict,
    const dictionary& props,
    const fvMesh& mesh,
    const std::vector<cloudTime>& clouds
)
{
    fitSettings s;
    s.closure = dict.get<word>("closure");
    if
    (
        s.closure != "quadratic" && s.closure != "hybrid"
     && s.closure != "closureFree"
    )
    {
        FatalIOErrorInFunction(dict)
            << "Keyword closure " << s.closure << " in " << dict.name()
            << ": expected quadratic, hybrid or closureFree"
            << exit(FatalIOError);
    }
    s.CImax = dict.getOrDefault<scalar>("CImax", 0.1);
    s.minFibers = dict.getOrDefault<label>("minFibers", 3);
    const scalar span = clouds.back().t - clouds.front().t;
    s.deltaT = dict.getOrDefault<scalar>("deltaT", span/2000);
    if (!(s.CImax > 0) || !(s.deltaT > 0) || s.minFibers < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Keywords CImax " << s.CImax << ", deltaT " << s.deltaT
            << ", minFibers " << s.minFibers << " in " << dict.name()
            << ": expected CImax > 0, deltaT > 0 [s], minFibers >= 1"
            << exit(FatalIOError);
    }
    s.aspectRatio = 0;
    const entry* ar = dict.findEntry("aspectRatio");
    const token first
    (
        ar && ar->isStream() && ar->stream().size()
      ? ar->stream()[0] : token(word("auto"))
    );
    if (!(first.isWord() && first.wordToken() == "auto"))
    {
        s.aspectRatio = dict.get<scalar>("aspectRatio");
        if (!(s.aspectRatio >= 1))
        {
            FatalIOErrorInFunction(dict)
                << "Keyword aspectRatio " << s.aspectRatio << " in "
                << dict.name() << ": expected auto or an effective aspect"
                << " ratio >= 1" << exit(FatalIOError);
        }
    }
    const dictionary cf(dict.subOrEmptyDict("closureFreeCoeffs"));
    s.replicas = cf.getOrDefault<label>("replicas", 32);
    s.seed = cf.getOrDefault<label>("seed", 1);
    if (s.replicas < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword closureFreeCoeffs/replicas " << s.replicas << " in "
            << dict.name() << ": expected >= 1" << exit(FatalIOError);
    }
    s.hydrodynamics = props.subDict("hydrodynamics").get<word>("model");
    s.planeNormal = Vector3::Zero();
    if (mesh.nSolutionD() == 2)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (mesh.solutionD()[d] != 1)
            {
                s.planeNormal(d) = 1;
            }
        }
    }
    return s;
}


//- Read the written clouds (times with lagrangian/<cloud>), in time order
std::vector<cloudTime> readClouds(Time& runTime, fvMesh& mesh, const word& name)
{
    std::vector<cloudTime> clouds;
    instantList times = runTime.times();
    forAll(times, i)
    {
        if (times[i].name() == runTime.constant())
        {
            continue;
        }
        runTime.setTime(times[i], i);
        if (!isDir(runTime.timePath()/cloud::prefix/name))
        {
            continue;
        }
        fiberCloud cloud(mesh, name);
        cloudTime ct;
        ct.t = runTime.value();
        ct.name = runTime.timeName();
        ct.fibers = readFibers(cloud);
        clouds.push_back(ct);
    }
    return clouds;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Fits the Folgar-Tucker interaction coefficient C_I along fluid"
        " pathlines through control volumes of a fiber run"
        " (system/fiberFitCIDict)."
    );
    // The fit reads the run's records (postProcessing, written by the
    // master of a parallel run) and the whole flow: serial only. Say so
    // before MPI starts rather than argList::noParallel()'s generic
    // "invalid option"
    for (int argi = 1; argi < argc; ++argi)
    {
        if (std::string(argv[argi]) == "-parallel")
        {
            FatalErrorInFunction
                << "fiberFitCI does not run in parallel: run it without"
                << " -parallel on the case (a parallel fiber run writes its"
                << " records into the case's postProcessing; reconstructPar"
                << " the flow case it reads if it is decomposed)"
                << exit(FatalError);
        }
    }
    argList::noParallel();
    argList::addOption("dict", "file", "Alternative fiberFitCIDict");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word dictName("fiberFitCIDict");
    #include "setSystemRunTimeDictionaryIO.H"
    IOdictionary dict(dictIO);
    const word cloudName
    (
        dict.getOrDefault<word>("cloud", fiberCloud::defaultName)
    );
    IOdictionary props
    (
        IOobject
        (
            cloudName + "Properties", runTime.constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );

    const std::vector<cloudTime> clouds(readClouds(runTime, mesh, cloudName));
    if (clouds.size() < 2)
    {
        FatalErrorInFunction
            << "The case has " << clouds.size() << " written times with the"
            << " cloud " << cloudName << ": the fit needs two or more"
            << exit(FatalError);
    }
    const fitSettings s(readSettings(dict, props, mesh, clouds));
    const List<controlVolume> volumes(readVolumes(dict, mesh));

    const word provider
    (
        props.subDict("flowProvider").get<word>("model")
    );
    if (provider == "live")
    {
        FatalIOErrorInFunction(props.subDict("flowProvider"))
            << "Keyword model live in " << props.name() << "/flowProvider:"
            << " the flow was solved with the fibers and is not stored as a"
            << " flow case; fiberFitCI follows pathlines through a frozen,"
            << " timeSeries or analytic flow" << exit(FatalIOError);
    }
    const scalar rho = props.subDict("material").get<scalar>("rho");
    autoPtr<flowProviderModel> flow(flowProviderModel::New(props, mesh, rho));
    const pathlineFlow pathFlow(flow(), mesh);

    Info<< nl << "fiberFitCI: " << clouds.size() << " written times of cloud "
        << cloudName << " (" << clouds.front().t << " to " << clouds.back().t
        << " s); flow " << provider << "; closure " << s.closure
        << (s.planeNormal.squaredNorm() > 0 ? "; planar form, normal " : "; 3-D")
        << (s.planeNormal.squaredNorm() > 0 ? toFoam(s.planeNormal) : vector::zero)
        << "; pathline RK4 step <= " << s.deltaT << " s; gradU "
        << "by central differences over " << pathFlow.delta() << " m where"
        << " the provider gives none; CImax " << s.CImax;
    if (s.closure == "closureFree")
    {
        Info<< "; " << s.replicas << " members per sampled segment, seed "
            << s.seed;
    }
    Info<< nl << "    lambda from "
        << (s.aspectRatio > 0 ? "aspectRatio " + Foam::name(s.aspectRatio)
          : "L/d per fiber (" + s.hydrodynamics + " rule)") << nl << endl;

    const fileName outDir(runTime.globalPath()/"postProcessing"/"fiberFitCI");
    mkDir(outDir);
    List<fitOutput> outs(volumes.size());
    forAll(volumes, vi)
    {
        Info<< "Control volume " << volumes[vi].name << " ("
            << volumes[vi].type << ", radius " << volumes[vi].radius << " m)"
            << endl;
        outs[vi] = fitVolume(volumes[vi], clouds, mesh, pathFlow, s);
        const fitOutput& o = outs[vi];
        if (!o.ok)
        {
            WarningInFunction
                << "Control volume " << o.name << ": " << o.reason
                << "; no fit" << endl;
            continue;
        }
        writeVolume(outDir, o, s.closure);
        Info<< "    pathline from " << o.x.front() << " at t = " << o.t.front()
            << " to " << o.x.back() << " at t = " << o.t.back() << ", "
            << o.t.size() << " samples, " << *std::min_element(o.n.begin(), o.n.end())
            << " to " << *std::max_element(o.n.begin(), o.n.end())
            << " fibers near it" << nl
            << "    effective aspect ratio " << o.re << ", lambda " << o.lambda
            << ", strain int gdot dt = " << o.strain << nl
            << "    C_I = " << o.fit.CI << " (S = " << o.fit.residual
            << ", S(0) = " << o.S0 << ", ||s(0)|| = " << o.s0
            << ", ciFloor = " << o.ciFloor << ", " << o.fit.nEvaluations
            << " integrations)" << nl
            << "    wrote " << outDir/o.name + ".csv" << nl << endl;
    }
    writeSummary(outDir, outs, s);
    Info<< "Wrote " << outDir/"summary.csv" << endl;

    if (dict.getOrDefault<bool>("plots", false))
    {
        const fileName script
        (
            getEnv("FIBERFOAM_DIR")
           /"applications/utilities/fiberFitCI/plotFitCI.py"
        );
        const string command("/usr/bin/python3 '" + script + "' '" + outDir + "'");
        Info<< "Running " << command.c_str() << endl;
        if (!isFile(script) || Foam::system(command) != 0)
        {
            FatalErrorInFunction
                << "plots true: '" << command.c_str() << "' failed"
                << exit(FatalError);
        }
    }

    Info<< "End\n" << endl;
    return 0;
}


// ************************************************************************* //
