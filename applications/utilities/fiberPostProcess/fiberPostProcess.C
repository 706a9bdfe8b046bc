/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    fiberPostProcess

Group
    grpPostProcessingUtilities

Description
    Post-processes a fiber cloud (MODEL.md "Orientation measures"): for
    each selected time that has the cloud it writes

      1. the fibers as polylines, VTK/fibers/<cloud>_<timeIndex>.vtp, with
         VTK/fibers/<cloud>.vtp.series for ParaView: one line per fiber
         through its hinges x_0 .. x_N, the chain the cloud steps: segments
         grouped and ordered by (fiberId, segmentIndex) as fiberCloud
         gathers them (sortIntoChains), the start hinge c_r - (l_r/2) p_r
         of the first segment r at its centre (not parked on a boundary
         face; segment 0 if all are) gives x_0 = x_r - sum_{i<r} l_i p_i
         (fiberChainMap::firstHinge) and x_{i+1} = x_i + l_i p_i the
         others (FiberSet::addFiber), so a fiber of N segments has N+1
         points. Point and cell data: fiberId, length (contour length
         sum l_i [m]) and nSegments; cell data also endToEnd (|R| [m],
         R = sum_i l_i p_i, which is x_N - x_0) and diameter [m]. ASCII
         XML, Float64 points (17 digits);

      2. Eulerian fields on the mesh, in the time directory (computed by
         fiberEulerianFields, as fiberCloud writes them at write times;
         named <field>.<cloud> for a cloud other than fiberCloud):
         - fiberA (volSymmTensorField): sum_s l_s p_s p_s / sum_s l_s over
           the segments s whose centre lies in the cell; zero where no
           centre lies;
         - fiberVolumeFraction (volScalarField): sum_s (pi/4) d_s^2 l_s / V
           over the same segments, V the cell volume. A segment is a
           cylinder of its axis length, not a capsule: at each interior
           hinge the caps of the two segments overlap in a full sphere, so
           summing capsules would count pi d^3/6 too much per hinge, while
           the cylinders add up to (pi/4) d^2 L, the fiber as a bent
           cylinder of its contour length L. The whole segment goes to the
           cell of its centre, so the field is exact in integral (sum of
           fiberVolumeFraction V = total fiber volume) but blocky where
           segments are longer than cells. Both fields have zeroGradient
           boundaries (for display);

      3. postProcessing/fiberStatistics/<time>/ (the case's, also when
         run in parallel):
         - orientation.csv: A = <p p> and A4 = <p p p p> (the 15
           independent components of the fully symmetric tensor), weighted
           by segment length (p = segment direction, w = l_s) and over the
           end-to-end vectors (p = R/|R|, R = sum_i l_i p_i, w = contour
           length L; a closed fiber with R = 0 is left out and counted),
           with the checks tr A, A4_iijj and
           max_ij |A4_ijkk - A_ij| (1, 1 and 0 for unit p);
         - psi.csv: psi(phi) over [-pi/2, pi/2) in the plane normal to
           -planeNormal, phi from the projection e1 of -flowDirection into
           that plane towards e2 = n x e1; p and -p are the same
           orientation, so phi is folded into [-pi/2, pi/2). Each segment
           counts with its projected length l_s |p_s - (p_s.n) n| (a
           segment along n has no in-plane angle and counts nothing);
           psi = weight fraction / bin width, so sum psi dphi = 1. An odd
           bin count centres a bin on phi = 0;
         - lengths.csv: one row per fiber in ascending contour length L
           with the cumulative number fraction F_n = k/N and the
           cumulative length fraction F_L = sum_{j<=k} L_j / sum_j L_j;
         - summary.csv: counts, total length, number- and length-averaged
           fiber length (L_n = sum L/N, L_w = sum L^2/sum L), fiber and
           domain volume, the volume-averaged fiberVolumeFraction
           (= fiber volume/domain volume), its maximum, and the domain
           mean of fiberA weighted by the fiber length in each cell
           (= the segment-length-weighted A).
      All values are written with 17 significant digits.

    With -plots it then runs bin/fiberPlots on the case, which draws the
    PNGs of postProcessing/fiberStatistics (see docs/postProcessing.md).

Usage
    fiberPostProcess [-case dir] [-cloud name] [-latestTime | -time ranges]
        [-planeNormal '(0 0 1)'] [-flowDirection '(1 0 0)'] [-nBins 45]
        [-plots] [-parallel]

    \table
        Option         | Description                            | Default
        -cloud         | name of the fiber cloud                | fiberCloud
        -planeNormal   | normal n of the psi(phi) plane         | (0 0 1)
        -flowDirection | phi = 0 direction (projected into the plane) | (1 0 0)
        -nBins         | number of psi(phi) bins over [-pi/2, pi/2) | 45
        -plots         | run fiberPlots on the case at the end  | off
    \endtable
    The usual time selection applies (-latestTime, -time, -noZero, ...);
    times without the cloud are skipped with a note. <timeIndex> is the
    solver's time index (uniform/time) or, for a time directory without
    one, its position among all times of the case; an existing .vtp.series
    keeps the entries of earlier runs whose files exist.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "timeSelector.H"
#include "fiberCloud.H"
#include "OFstream.H"
#include "ListListOps.H"
#include "foamVtkSeriesWriter.H"
#include "fiberEulerianFields.H"
#include "fiberChainOrder.H"
#include "fiberChainMap.H"
#include "coreVectors.H"

#include <algorithm>
#include <limits>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Significant digits that make a double round-trip through text
const int fullPrecision = std::numeric_limits<scalar>::max_digits10;

const char* const xyz = "xyz";


//- The segments of the cloud, all processors' on the master
struct segmentTable
{
    labelList fiberId;
    labelList segmentIndex;
    //- fiberSegment status (>= fiberCloud::statusOutlet: parked on a
    //  boundary face, not at its centre)
    labelList status;
    pointField centre;
    vectorField direction;
    scalarField length;
    scalarField diameter;

    //- Start hinge c - (l/2) p of segment si (fiberSegment::startHinge)
    point startHinge(const label si) const
    {
        return centre[si] - 0.5*length[si]*direction[si];
    }

    //- End hinge c + (l/2) p of segment si (fiberSegment::endHinge)
    point endHinge(const label si) const
    {
        return centre[si] + 0.5*length[si]*direction[si];
    }
};


//- One fiber, assembled from its segments
struct fiberChain
{
    label id;
    //- Indices into the segmentTable, in segmentIndex order
    labelList segments;
    //- Hinges x_0 .. x_N
    pointField hinges;
    //- Contour length L = sum l_i [m]
    scalar length;
    //- End-to-end vector R = sum_i l_i p_i (= x_N - x_0) [m]
    vector endToEnd;
    //- Diameter of the first segment [m]
    scalar diameter;
};


//- Moments of the orientation: sum w p p and sum w p p p p
struct orientationMoments
{
    label count = 0;
    scalar weight = 0;
    symmTensor sumA = Zero;
    scalar sumA4[3][3][3][3] = {};

    void add(const vector& p, const scalar w)
    {
        ++count;
        weight += w;
        sumA += w*sqr(p);
        for (direction i = 0; i < 3; ++i)
        for (direction j = 0; j < 3; ++j)
        for (direction k = 0; k < 3; ++k)
        for (direction l = 0; l < 3; ++l)
        {
            sumA4[i][j][k][l] += w*p[i]*p[j]*p[k]*p[l];
        }
    }

    //- A = sum w p p / sum w (zero without weight)
    symmTensor A() const
    {
        return weight > 0 ? symmTensor(sumA/weight) : symmTensor(Zero);
    }

    scalar A4(direction i, direction j, direction k, direction l) const
    {
        return weight > 0 ? sumA4[i][j][k][l]/weight : 0;
    }
};


//- Gather a list from all processors onto the master, in processor order
template<class Type>
List<Type> gatherToMaster(const UList<Type>& local)
{
    List<List<Type>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local;
    Pstream::gatherList(all);
    return ListListOps::combine<List<Type>>(all, accessOp<List<Type>>());
}


//- The local segments of the cloud
segmentTable localSegments(const fiberCloud& cloud)
{
    segmentTable s;
    const label n = cloud.size();
    s.fiberId.setSize(n);
    s.segmentIndex.setSize(n);
    s.status.setSize(n);
    s.centre.setSize(n);
    s.direction.setSize(n);
    s.length.setSize(n);
    s.diameter.setSize(n);

    label i = 0;
    for (const fiberSegment& seg : cloud)
    {
        s.fiberId[i] = seg.fiberId();
        s.segmentIndex[i] = seg.segmentIndex();
        s.status[i] = seg.status();
        s.centre[i] = seg.position();
        s.direction[i] = seg.direction();
        s.length[i] = seg.length();
        s.diameter[i] = seg.diameter();
        ++i;
    }
    return s;
}


//- All segments on the master
segmentTable gatherSegments(const segmentTable& local)
{
    segmentTable s;
    s.fiberId = gatherToMaster(local.fiberId);
    s.segmentIndex = gatherToMaster(local.segmentIndex);
    s.status = gatherToMaster(local.status);
    s.centre = gatherToMaster<point>(local.centre);
    s.direction = gatherToMaster<vector>(local.direction);
    s.length = gatherToMaster<scalar>(local.length);
    s.diameter = gatherToMaster<scalar>(local.diameter);
    return s;
}


//- A row of the segmentTable under its chain key
struct segmentRef
{
    label fiberId;
    label index;
    label row;
};


//- The rows of the table in chain order, fibers in id order and segments
//  in segmentIndex order (sortIntoChains: the cloud's gather's order)
std::vector<segmentRef> chainOrder(const segmentTable& s)
{
    std::vector<segmentRef> refs;
    refs.reserve(s.fiberId.size());
    forAll(s.fiberId, si)
    {
        refs.push_back({s.fiberId[si], s.segmentIndex[si], si});
    }
    sortIntoChains
    (
        refs,
        [](const segmentRef& r) { return chainKey(r.fiberId, r.index); }
    );
    return refs;
}


//- The gaps in the segmentIndex sequence of the chain refs[b, e); two
//  segments with the same segmentIndex are an error
label indexGaps
(
    const std::vector<segmentRef>& refs,
    const label b,
    const label e,
    const word& cloudName
)
{
    label nGaps = 0;
    for (label k = b + 1; k < e; ++k)
    {
        if (refs[k].index == refs[k - 1].index)
        {
            FatalErrorInFunction
                << "Cloud " << cloudName << ": fiber " << refs[k].fiberId
                << " has two segments with segmentIndex " << refs[k].index
                << exit(FatalError);
        }
        if (refs[k].index != refs[k - 1].index + 1)
        {
            ++nGaps;
        }
    }
    return nGaps;
}


//- The largest distance between the end hinge of a segment and the start
//  hinge of the next, from the particle data (roundoff for a connected
//  chain)
scalar largestHingeGap(const segmentTable& s, const labelUList& segments)
{
    scalar gap = 0;
    for (label k = 1; k < segments.size(); ++k)
    {
        gap = max
        (
            gap,
            mag(s.startHinge(segments[k]) - s.endHinge(segments[k - 1]))
        );
    }
    return gap;
}


//- The segment a chain is built from (as fiberChainMap's gather): the
//  first whose particle is at its centre (status < statusOutlet), segment
//  0 if all are parked on boundary faces
label referenceSegment(const segmentTable& s, const labelUList& segments)
{
    forAll(segments, k)
    {
        if (s.status[segments[k]] < fiberCloud::statusOutlet)
        {
            return k;
        }
    }
    return 0;
}


//- Fiber id from its rows of the table (in chain order), with the hinges
//  of the chain the cloud steps: the first from the start hinge of the
//  reference segment (fiberChainMap::firstHinge), the others rebuilt from
//  it, x_{i+1} = x_i + l_i p_i (FiberSet::addFiber)
fiberChain buildChain
(
    const segmentTable& s,
    const label id,
    const labelUList& segments
)
{
    std::vector<fiberCore::Vector3> dirs;
    std::vector<double> lengths;
    for (const label si : segments)
    {
        dirs.push_back(toEigen(s.direction[si]));
        lengths.push_back(s.length[si]);
    }
    const label ref = referenceSegment(s, segments);
    fiberCore::FiberMaterial m;
    m.d = s.diameter[segments[0]];
    fiberCore::FiberSet chain;
    chain.addFiber
    (
        fiberChainMap::firstHinge
        (
            s.startHinge(segments[ref]), dirs, lengths, ref
        ),
        dirs, lengths, m, id
    );

    fiberChain f;
    f.id = id;
    f.segments = segments;
    f.hinges.setSize(chain.x.size());
    forAll(f.hinges, h)
    {
        f.hinges[h] = toFoam(chain.x[h]);
    }
    f.diameter = m.d;
    // L and R = sum_i l_i p_i from the particle data (R is the chain's
    // x_N - x_0 but for the roundoff of the rebuild)
    f.length = 0;
    f.endToEnd = Zero;
    for (const label si : segments)
    {
        f.length += s.length[si];
        f.endToEnd += s.length[si]*s.direction[si];
    }
    return f;
}


//- Group the segments by fiberId, order them by segmentIndex and build
//  each fiber's chain (buildChain). Two segments with the same fiberId and
//  segmentIndex are an error; a gap in the indices is a warning (the chain
//  joins the segments in index order), and the log reports the largest
//  gap between the end and start hinges of consecutive segments
List<fiberChain> assembleFibers(const segmentTable& s, const word& cloudName)
{
    const std::vector<segmentRef> refs(chainOrder(s));
    DynamicList<fiberChain> fibers;
    label nGaps = 0;
    scalar maxMismatch = 0;
    forEachChain
    (
        refs,
        [](const segmentRef& r) { return r.fiberId; },
        [&](const label id, const label b, const label e)
        {
            nGaps += indexGaps(refs, b, e, cloudName);
            labelList segments(e - b);
            forAll(segments, k)
            {
                segments[k] = refs[b + k].row;
            }
            maxMismatch = max(maxMismatch, largestHingeGap(s, segments));
            fibers.append(buildChain(s, id, segments));
        }
    );

    if (nGaps)
    {
        WarningInFunction
            << "Cloud " << cloudName << ": " << nGaps << " gaps in the"
            << " segmentIndex sequence of a fiber; the polylines join the"
            << " segments in index order" << endl;
    }
    Info<< "    " << fibers.size() << " fibers, " << s.fiberId.size()
        << " segments; largest gap between the end hinge of a segment and"
        << " the start hinge of the next: " << maxMismatch << " m" << endl;

    return List<fiberChain>(std::move(fibers));
}


//- The polylines as VTK XML PolyData (ASCII)
void writePolylines
(
    const fileName& file,
    const scalar time,
    const List<fiberChain>& fibers
)
{
    label nPoints = 0;
    for (const fiberChain& f : fibers)
    {
        nPoints += f.hinges.size();
    }

    OFstream os(file);
    os.precision(fullPrecision);

    os  << "<?xml version='1.0'?>" << nl
        << "<VTKFile type='PolyData' version='1.0' byte_order='LittleEndian'"
        << " header_type='UInt64'>" << nl
        << "<!-- fiberPostProcess: fiber polylines time='" << time
        << "' -->" << nl
        << "<PolyData>" << nl
        << "<FieldData>" << nl
        << "<DataArray type='Float64' Name='TimeValue' NumberOfTuples='1'"
        << " format='ascii'>" << time << "</DataArray>" << nl
        << "</FieldData>" << nl
        << "<Piece NumberOfPoints='" << nPoints << "' NumberOfVerts='0'"
        << " NumberOfLines='" << fibers.size() << "' NumberOfStrips='0'"
        << " NumberOfPolys='0'>" << nl;

    // One value per fiber, repeated for each of its points when perPoint
    auto perFiber = [&](const char* type, const char* name, auto value,
        const bool perPoint)
    {
        os  << "<DataArray type='" << type << "' Name='" << name
            << "' format='ascii'>" << nl;
        for (const fiberChain& f : fibers)
        {
            const label nRep = perPoint ? f.hinges.size() : 1;
            for (label r = 0; r < nRep; ++r)
            {
                os  << value(f) << nl;
            }
        }
        os  << "</DataArray>" << nl;
    };
    const auto id = [](const fiberChain& f) { return f.id; };
    const auto length = [](const fiberChain& f) { return f.length; };
    const auto nSeg = [](const fiberChain& f) { return f.segments.size(); };

    os  << "<PointData Scalars='fiberId'>" << nl;
    perFiber("Int64", "fiberId", id, true);
    perFiber("Float64", "length", length, true);
    perFiber("Int64", "nSegments", nSeg, true);
    os  << "<DataArray type='Int64' Name='hingeIndex' format='ascii'>" << nl;
    for (const fiberChain& f : fibers)
    {
        forAll(f.hinges, h)
        {
            os  << h << nl;
        }
    }
    os  << "</DataArray>" << nl
        << "</PointData>" << nl;

    os  << "<CellData Scalars='fiberId'>" << nl;
    perFiber("Int64", "fiberId", id, false);
    perFiber("Float64", "length", length, false);
    perFiber("Int64", "nSegments", nSeg, false);
    perFiber
    (
        "Float64", "endToEnd",
        [](const fiberChain& f) { return mag(f.endToEnd); }, false
    );
    perFiber
    (
        "Float64", "diameter",
        [](const fiberChain& f) { return f.diameter; }, false
    );
    os  << "</CellData>" << nl;

    os  << "<Points>" << nl
        << "<DataArray type='Float64' NumberOfComponents='3'"
        << " format='ascii'>" << nl;
    for (const fiberChain& f : fibers)
    {
        for (const point& x : f.hinges)
        {
            os  << x.x() << ' ' << x.y() << ' ' << x.z() << nl;
        }
    }
    os  << "</DataArray>" << nl
        << "</Points>" << nl;

    os  << "<Lines>" << nl
        << "<DataArray type='Int64' Name='connectivity' format='ascii'>"
        << nl;
    label pointi = 0;
    for (const fiberChain& f : fibers)
    {
        forAll(f.hinges, h)
        {
            os  << pointi++ << (h + 1 < f.hinges.size() ? ' ' : '\n');
        }
    }
    os  << "</DataArray>" << nl
        << "<DataArray type='Int64' Name='offsets' format='ascii'>" << nl;
    label offset = 0;
    for (const fiberChain& f : fibers)
    {
        offset += f.hinges.size();
        os  << offset << nl;
    }
    os  << "</DataArray>" << nl
        << "</Lines>" << nl
        << "</Piece>" << nl
        << "</PolyData>" << nl
        << "</VTKFile>" << nl;
}


//- One row of orientation.csv
void writeOrientationRow
(
    OFstream& os,
    const char* weighting,
    const orientationMoments& m
)
{
    const symmTensor A(m.A());
    os  << weighting << ',' << m.count << ',' << m.weight;
    for (direction c = 0; c < symmTensor::nComponents; ++c)
    {
        os  << ',' << A[c];
    }
    os  << ',' << tr(A);

    for (direction i = 0; i < 3; ++i)
    for (direction j = i; j < 3; ++j)
    for (direction k = j; k < 3; ++k)
    for (direction l = k; l < 3; ++l)
    {
        os  << ',' << m.A4(i, j, k, l);
    }

    scalar trace = 0;
    scalar contractionError = 0;
    const tensor Afull(A);
    for (direction i = 0; i < 3; ++i)
    {
        for (direction j = 0; j < 3; ++j)
        {
            trace += m.A4(i, i, j, j);
            scalar c = 0;
            for (direction k = 0; k < 3; ++k)
            {
                c += m.A4(i, j, k, k);
            }
            contractionError =
                max(contractionError, mag(c - Afull(i, j)));
        }
    }
    os  << ',' << trace << ',' << contractionError << nl;
}


void writeOrientation
(
    const fileName& file,
    const scalar time,
    const orientationMoments& segments,
    const orientationMoments& endToEnd,
    const label nClosed
)
{
    OFstream os(file);
    os.precision(fullPrecision);
    os  << "# fiberPostProcess: orientation tensors A = <pp>, A4 = <pppp>"
        << " at time " << time << nl
        << "# segmentLength: p = segment direction, weight = segment length;"
        << " endToEnd: p = end-to-end unit vector, weight = contour length ("
        << nClosed << " closed fibers left out)" << nl
        << "weighting,count,weight,Axx,Axy,Axz,Ayy,Ayz,Azz,trA";
    for (direction i = 0; i < 3; ++i)
    for (direction j = i; j < 3; ++j)
    for (direction k = j; k < 3; ++k)
    for (direction l = k; l < 3; ++l)
    {
        os  << ",A4_" << xyz[i] << xyz[j] << xyz[k] << xyz[l];
    }
    os  << ",A4_iijj,maxErrA4_ijkk" << nl;
    writeOrientationRow(os, "segmentLength", segments);
    writeOrientationRow(os, "endToEnd", endToEnd);
}


void writePsi
(
    const fileName& file,
    const scalar time,
    const scalarField& binWeight,
    const vector& n,
    const vector& e1
)
{
    const scalar total = sum(binWeight);
    const scalar dphi = constant::mathematical::pi/binWeight.size();

    OFstream os(file);
    os.precision(fullPrecision);
    os  << "# fiberPostProcess: psi(phi) at time " << time
        << ", plane normal " << n << ", phi = 0 along " << e1
        << ", weight = projected segment length [m], psi [1/rad]" << nl
        << "bin,phiLow,phiHigh,phiCentre,weight,fraction,psi" << nl;
    forAll(binWeight, b)
    {
        const scalar lo = -constant::mathematical::piByTwo + b*dphi;
        const scalar hi = -constant::mathematical::piByTwo + (b + 1)*dphi;
        const scalar fraction = total > 0 ? binWeight[b]/total : 0;
        os  << b << ',' << lo << ',' << hi << ',' << 0.5*(lo + hi)
            << ',' << binWeight[b] << ',' << fraction << ','
            << fraction/dphi << nl;
    }
}


void writeLengths
(
    const fileName& file,
    const scalar time,
    const List<fiberChain>& fibers
)
{
    labelList order(identity(fibers.size()));
    std::stable_sort
    (
        order.begin(),
        order.end(),
        [&fibers](const label a, const label b)
        {
            return fibers[a].length < fibers[b].length;
        }
    );
    scalar total = 0;
    for (const fiberChain& f : fibers)
    {
        total += f.length;
    }

    OFstream os(file);
    os.precision(fullPrecision);
    os  << "# fiberPostProcess: fiber lengths at time " << time
        << " in ascending order; cumNumber = k/N, cumLength = sum of the"
        << " k shortest lengths / total length" << nl
        << "rank,fiberId,nSegments,length,endToEnd,diameter,cumNumber,"
        << "cumLength" << nl;
    scalar cumulative = 0;
    forAll(order, k)
    {
        const fiberChain& f = fibers[order[k]];
        cumulative += f.length;
        os  << k + 1 << ',' << f.id << ',' << f.segments.size() << ','
            << f.length << ',' << mag(f.endToEnd) << ',' << f.diameter << ','
            << scalar(k + 1)/fibers.size() << ',' << cumulative/total << nl;
    }
}


//- Parse a direction option: a non-zero vector, returned as a unit vector
vector unitOption(const argList& args, const word& name, const vector& deflt)
{
    const vector v(args.getOrDefault<vector>(name, deflt));
    if (mag(v) < VSMALL)
    {
        FatalErrorInFunction
            << "Option -" << name << " " << v << ": expected a non-zero"
            << " vector" << exit(FatalError);
    }
    return v/mag(v);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Fiber polylines (.vtp), fiberA and fiberVolumeFraction fields and"
        " orientation/length statistics of a fiber cloud."
    );
    timeSelector::addOptions(false, false);
    argList::addOption("cloud", "name", "Fiber cloud (default fiberCloud)");
    argList::addOption
    (
        "planeNormal", "vector", "Normal of the psi(phi) plane (default z)"
    );
    argList::addOption
    (
        "flowDirection", "vector", "Direction of phi = 0 (default x)"
    );
    argList::addOption
    (
        "nBins", "N", "psi(phi) bins over [-pi/2, pi/2) (default 45)"
    );
    argList::addBoolOption("plots", "Run fiberPlots on the case at the end");

    #include "setRootCase.H"
    #include "createTime.H"

    const word cloudName
    (
        args.getOrDefault<word>("cloud", fiberCloud::defaultName)
    );
    const vector n(unitOption(args, "planeNormal", vector(0, 0, 1)));
    const vector flow(unitOption(args, "flowDirection", vector(1, 0, 0)));
    vector e1(flow - (flow & n)*n);
    if (mag(e1) < 1e-6)
    {
        FatalErrorInFunction
            << "Option -flowDirection " << flow << " is normal to the psi"
            << " plane (-planeNormal " << n << "): it has no direction in"
            << " that plane" << exit(FatalError);
    }
    e1 /= mag(e1);
    const vector e2(n ^ e1);
    const label nBins(args.getOrDefault<label>("nBins", 45));
    if (nBins < 1)
    {
        FatalErrorInFunction
            << "Option -nBins " << nBins << ": expected 1 or more"
            << exit(FatalError);
    }
    Info<< "Cloud " << cloudName << "; psi(phi) in the plane normal to " << n
        << ", phi = 0 along " << e1 << ", " << nBins << " bins" << nl << endl;

    instantList timeDirs = timeSelector::select0(runTime, args);

    #include "createMesh.H"

    const fileName vtkDir(runTime.globalPath()/"VTK"/"fibers");
    const fileName seriesName(vtkDir/cloudName + ".vtp");
    vtk::seriesWriter series;
    if (Pstream::master())
    {
        // Keep the entries of earlier runs whose files still exist
        series.load(seriesName, true);
    }

    // The time index of a time directory without uniform/time (e.g. one
    // that fiberSeed wrote) is its position among all the case's times, so
    // that -latestTime names its .vtp as a run over all times does; with
    // uniform/time, setTime takes the solver's index from there
    wordList allTimeNames;
    for (const instant& t : runTime.times())
    {
        if (t.name() != runTime.constant())
        {
            allTimeNames.append(t.name());
        }
    }

    label nDone = 0;
    forAll(timeDirs, timei)
    {
        runTime.setTime
        (
            timeDirs[timei],
            max(allTimeNames.find(timeDirs[timei].name()), label(0))
        );
        Info<< "Time = " << runTime.timeName() << endl;
        mesh.readUpdate();

        const bool hasCloud = returnReduce
        (
            isDir(runTime.timePath()/cloud::prefix/cloudName),
            orOp<bool>()
        );
        if (!hasCloud)
        {
            Info<< "    no cloud " << cloudName << ": skipped" << nl << endl;
            continue;
        }

        fiberCloud segmentCloud(mesh, cloudName);

        // ---- Eulerian fields (each processor its own cells) --------------
        const fiberEulerianFields eulerian(segmentCloud);
        const volScalarField& fiberVolumeFraction = eulerian.volumeFraction();
        eulerian.A().write();
        fiberVolumeFraction.write();

        const scalar fiberVolume = eulerian.fiberVolume();
        const label nOccupied = eulerian.nOccupied();
        const symmTensor& meanFiberA = eulerian.meanA();
        const scalar domainVolume = gSum(mesh.V());
        const scalar meanVolumeFraction =
            gSum(fiberVolumeFraction.primitiveField()*mesh.V())/domainVolume;
        const scalar maxVolumeFraction =
            gMax(fiberVolumeFraction.primitiveField());

        // ---- Lagrangian statistics (master) ----------------------------
        const segmentTable segments
        (
            gatherSegments(localSegments(segmentCloud))
        );

        if (Pstream::master())
        {
            const List<fiberChain> fibers
            (
                assembleFibers(segments, cloudName)
            );

            // Polylines
            mkDir(vtkDir);
            const fileName vtpName
            (
                cloudName + "_" + Foam::name(runTime.timeIndex()) + ".vtp"
            );
            writePolylines(vtkDir/vtpName, runTime.value(), fibers);
            series.append(runTime.value(), vtpName);
            series.sort();
            series.write(seriesName);

            // Orientation moments and psi(phi)
            orientationMoments segmentMoments;
            orientationMoments endToEndMoments;
            scalarField binWeight(nBins, Zero);
            const scalar dphi = constant::mathematical::pi/nBins;
            forAll(segments.fiberId, si)
            {
                const vector& p = segments.direction[si];
                const scalar l = segments.length[si];
                segmentMoments.add(p, l);

                const scalar lProjected = l*mag(p - (p & n)*n);
                if (lProjected > 0)
                {
                    scalar phi = std::atan2(p & e2, p & e1);
                    // p and -p: fold (-pi, pi] into [-pi/2, pi/2); both
                    // shifts by pi are exact in floating point
                    if (phi >= constant::mathematical::piByTwo)
                    {
                        phi -= constant::mathematical::pi;
                    }
                    else if (phi < -constant::mathematical::piByTwo)
                    {
                        phi += constant::mathematical::pi;
                    }
                    const label b = min
                    (
                        max
                        (
                            label((phi + constant::mathematical::piByTwo)/dphi),
                            label(0)
                        ),
                        nBins - 1
                    );
                    binWeight[b] += lProjected;
                }
            }
            label nClosed = 0;
            scalar totalLength = 0;
            scalar sumLength2 = 0;
            for (const fiberChain& f : fibers)
            {
                totalLength += f.length;
                sumLength2 += sqr(f.length);
                const scalar r = mag(f.endToEnd);
                if (r > 0)
                {
                    endToEndMoments.add(f.endToEnd/r, f.length);
                }
                else
                {
                    ++nClosed;
                }
            }

            const fileName statsDir
            (
                runTime.globalPath()/"postProcessing"/"fiberStatistics"
               /runTime.timeName()
            );
            mkDir(statsDir);
            writeOrientation
            (
                statsDir/"orientation.csv", runTime.value(),
                segmentMoments, endToEndMoments, nClosed
            );
            writePsi(statsDir/"psi.csv", runTime.value(), binWeight, n, e1);
            writeLengths(statsDir/"lengths.csv", runTime.value(), fibers);

            const label nFibers = fibers.size();
            const scalar Ln = nFibers ? totalLength/nFibers : 0;
            const scalar Lw = totalLength > 0 ? sumLength2/totalLength : 0;
            {
                OFstream os(statsDir/"summary.csv");
                os.precision(fullPrecision);
                os  << "# fiberPostProcess: cloud " << cloudName
                    << " at time " << runTime.timeName() << nl
                    << "quantity,value" << nl
                    << "time," << runTime.value() << nl
                    << "nFibers," << nFibers << nl
                    << "nSegments," << segments.fiberId.size() << nl
                    << "totalLength," << totalLength << nl
                    << "numberAverageLength," << Ln << nl
                    << "lengthAverageLength," << Lw << nl
                    << "fiberVolume," << fiberVolume << nl
                    << "domainVolume," << domainVolume << nl
                    << "meanVolumeFraction," << meanVolumeFraction << nl
                    << "maxVolumeFraction," << maxVolumeFraction << nl
                    << "occupiedCells," << nOccupied << nl;
                for (direction i = 0; i < 3; ++i)
                for (direction j = i; j < 3; ++j)
                {
                    os  << "meanFiberA_" << xyz[i] << xyz[j] << ','
                        << tensor(meanFiberA)(i, j) << nl;
                }
            }

            const symmTensor A(segmentMoments.A());
            Info<< "    A (segment-length weighted) = " << A
                << ", tr A = " << tr(A) << nl
                << "    A (end-to-end) = " << endToEndMoments.A() << nl
                << "    total length " << totalLength << " m, L_n = " << Ln
                << " m, L_w = " << Lw << " m" << nl
                << "    fiberVolumeFraction: domain mean "
                << meanVolumeFraction << ", max " << maxVolumeFraction
                << ", " << nOccupied << " cells with fibers" << nl
                << "    wrote " << vtkDir/vtpName << ", " << eulerian.A().name()
                << ", " << fiberVolumeFraction.name() << " and " << statsDir
                << nl << endl;
        }
        ++nDone;
    }

    if (!nDone)
    {
        WarningInFunction
            << "No selected time has the cloud " << cloudName << endl;
    }

    if (args.found("plots") && Pstream::master() && nDone)
    {
        const fileName script(getEnv("FIBERFOAM_DIR")/"bin"/"fiberPlots");
        if (!isFile(script))
        {
            FatalErrorInFunction
                << "Option -plots: cannot find " << script
                << " (source fiberFoam's etc/bashrc)" << exit(FatalError);
        }
        const string command
        (
            script + " -case '" + runTime.globalPath() + "'"
        );
        Info<< "Running " << command.c_str() << endl;
        if (Foam::system(command) != 0)
        {
            FatalErrorInFunction
                << "Option -plots: '" << command.c_str() << "' failed"
                << exit(FatalError);
        }
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
