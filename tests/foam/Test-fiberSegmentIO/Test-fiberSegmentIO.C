/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    Test-fiberSegmentIO

Description
    Round trips of the fiberSegment fields; exits non-zero on any mismatch.

    -stream: one particle through a stream, in ASCII, in native binary, and
             through the non-native binary path (a block written with 64-bit
             labels and 32-bit scalars, composed byte by byte here).
    -write:  writes a cloud of known segments at the current time, in the
             case's writeFormat;
    -read:   reads it back and compares every field, the dynamic state
             (status, rates, AB2 history, split family, hinge angle)
             included.

    Tolerances: binary must be exact. ASCII is written with writePrecision
    digits, so each value carries a relative rounding error of at most
    0.5e-(writePrecision-1); the test allows 1e-(writePrecision-1). The
    non-native block holds floats: relative error <= 2^-24 = 6.0e-8,
    allowed 1e-7.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fiberCloud.H"
#include "StringStream.H"
#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

label nFailed = 0;

void check(bool ok, const string& what)
{
    if (!ok)
    {
        ++nFailed;
        Info<< "FAILED: " << what.c_str() << nl;
    }
}

bool near(scalar a, scalar b, scalar relTol)
{
    return mag(a - b) <= relTol*max(mag(a), mag(b)) + VSMALL;
}

bool near(const vector& a, const vector& b, scalar relTol)
{
    return mag(a - b) <= relTol*max(mag(a), mag(b)) + VSMALL;
}

// The known segments: values that exercise every digit of the format
struct expected
{
    point c;
    label fiberId;
    label segI;
    vector p;
    scalar l;
    scalar d;
    // The dynamic state (optional on reading)
    label status;
    label hasHistory;
    label family;
    label familyIndex;
    vector v;
    vector w;
    vector vHist;
    vector wHist;
    scalar hingeAngle;
    vector hinge;
};

List<expected> knownSegments(const fvMesh& mesh)
{
    const boundBox& bb = mesh.bounds();
    List<expected> e(7);
    forAll(e, k)
    {
        const scalar f = (k + 0.5)/e.size();
        e[k].c = bb.min() + cmptMultiply(bb.span(), vector(f, 0.3 + 0.4*f*f, 0.7 - 0.5*f));
        e[k].fiberId = 1000 + k/3;
        e[k].segI = k % 3;
        e[k].p = normalised(vector(1.0/3.0 + k, std::sqrt(2.0), -std::exp(-k/7.0)));
        e[k].l = 1e-4*(1.0 + k/7.0);
        e[k].d = 1.5e-5 + k*1.234567890123e-7;
        e[k].status = k % 4;
        e[k].hasHistory = k % 2;
        e[k].family = k > 3 ? 2000 + k : -1;
        e[k].familyIndex = k + 1;
        e[k].v = vector(1.0/7.0, -k*std::sqrt(3.0), 1e-9/(k + 1));
        e[k].w = vector(-std::exp(1.0*k), 2.0/3.0, 0.1*k);
        e[k].vHist = e[k].v*(1 + 1.0/11.0);
        e[k].wHist = e[k].w*(1 - 1.0/13.0);
        e[k].hingeAngle = std::atan(1.0)*k/9.0;
        e[k].hinge = e[k].c - 0.5*e[k].l*e[k].p + vector(1e-3/3.0, 0, -k/7.0);
    }
    return e;
}

bool sameSegment
(
    const fiberSegment& s,
    const expected& e,
    scalar relTol
)
{
    return
        s.fiberId() == e.fiberId && s.segmentIndex() == e.segI
     && near(s.direction(), e.p, relTol)
     && near(s.length(), e.l, relTol)
     && near(s.diameter(), e.d, relTol)
     && near(s.position(), e.c, max(relTol, 1e-12))
     && s.status() == e.status && s.hasHistory() == e.hasHistory
     && s.family() == e.family && s.familyIndex() == e.familyIndex
     && near(s.v(), e.v, relTol) && near(s.w(), e.w, relTol)
     && near(s.vHist(), e.vHist, relTol) && near(s.wHist(), e.wHist, relTol)
     && near(s.hingeAngle(), e.hingeAngle, relTol)
     && near(s.hinge(), e.hinge, relTol);
}


void setState(fiberSegment& s, const expected& e)
{
    s.status() = e.status;
    s.hasHistory() = e.hasHistory;
    s.family() = e.family;
    s.familyIndex() = e.familyIndex;
    s.v() = e.v;
    s.w() = e.w;
    s.vHist() = e.vHist;
    s.wHist() = e.wHist;
    s.hingeAngle() = e.hingeAngle;
    s.hinge() = e.hinge;
}

template<class T>
void appendRaw(std::string& buf, T value)
{
    buf.append(reinterpret_cast<const char*>(&value), sizeof(T));
}


void streamRoundTrips(const fvMesh& mesh)
{
    const expected e = knownSegments(mesh)[3];
    fiberSegment s
    (
        mesh, e.c, mesh.findCell(e.c), e.fiberId, e.segI, e.p, e.l, e.d
    );
    setState(s, e);

    // ASCII, at full precision
    {
        OStringStream os(IOstream::ASCII);
        os.precision(17);
        os << s;
        IStringStream is(os.str(), IOstream::ASCII);
        fiberSegment r(mesh, is, true, true);
        check(sameSegment(r, e, 1e-15), "stream ASCII round trip");
    }

    // Native binary: exact
    {
        OStringStream os(IOstream::BINARY);
        os << s;
        IStringStream is(os.str(), IOstream::BINARY);
        fiberSegment r(mesh, is, true, true);
        check
        (
            sameSegment(r, e, 0) && r.position() == s.position(),
            "stream native binary round trip"
        );
    }

    // Non-native binary: 64-bit labels, 32-bit scalars
    {
        const barycentric& b = s.coordinates();
        std::string buf("(");
        for (direction i = 0; i < 4; ++i)
        {
            appendRaw<float>(buf, b[i]);
        }
        appendRaw<int64_t>(buf, s.cell());
        appendRaw<int64_t>(buf, s.tetFace());
        appendRaw<int64_t>(buf, s.tetPt());
        appendRaw<int64_t>(buf, s.face());
        appendRaw<float>(buf, s.stepFraction());
        appendRaw<int64_t>(buf, s.origProc());
        appendRaw<int64_t>(buf, s.origId());
        buf += ")(";
        appendRaw<int64_t>(buf, e.fiberId);
        appendRaw<int64_t>(buf, e.segI);
        appendRaw<int64_t>(buf, e.status);
        appendRaw<int64_t>(buf, e.hasHistory);
        appendRaw<int64_t>(buf, e.family);
        appendRaw<int64_t>(buf, e.familyIndex);
        for (const vector* x : {&e.p, &e.v, &e.w, &e.vHist, &e.wHist})
        {
            for (direction i = 0; i < 3; ++i)
            {
                appendRaw<float>(buf, (*x)[i]);
            }
        }
        appendRaw<float>(buf, e.l);
        appendRaw<float>(buf, e.d);
        appendRaw<float>(buf, e.hingeAngle);
        for (direction i = 0; i < 3; ++i)
        {
            appendRaw<float>(buf, e.hinge[i]);
        }
        buf += ")";

        IStringStream is(buf, IOstream::BINARY);
        is.setLabelByteSize(8);
        is.setScalarByteSize(4);
        fiberSegment r(mesh, is, true, true);
        check(sameSegment(r, e, 1e-7), "stream non-native binary read");
        check(r.cell() == s.cell(), "stream non-native binary read: cell");
    }
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addBoolOption("stream", "Stream round trips");
    argList::addBoolOption("write", "Write the known cloud");
    argList::addBoolOption("read", "Read the cloud back and compare");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    if (args.found("stream"))
    {
        streamRoundTrips(mesh);
    }

    const List<expected> known(knownSegments(mesh));

    if (args.found("write"))
    {
        fiberCloud cloud(mesh, "ioTest", false);
        for (const expected& e : known)
        {
            check
            (
                cloud.addSegment(e.c, e.fiberId, e.segI, e.p, e.l, e.d),
                "segment inside the mesh"
            );
        }
        label k = 0;
        for (fiberSegment& s : cloud)
        {
            setState(s, known[k++]);
        }
        cloud.write();
        Info<< "Wrote " << cloud.size() << " segments in "
            << IOstream::formatNames[runTime.writeFormat()] << nl;
    }

    if (args.found("read"))
    {
        const bool binary = runTime.writeFormat() == IOstream::BINARY;
        const scalar relTol =
            binary ? 0 : std::pow(10.0, 1 - label(IOstream::defaultPrecision()));

        fiberCloud cloud(mesh, "ioTest");
        check(cloud.size() == known.size(), "number of segments read");
        label k = 0;
        for (const fiberSegment& s : cloud)
        {
            check
            (
                k < known.size() && sameSegment(s, known[k], relTol),
                "segment " + Foam::name(k) + " read back"
            );
            ++k;
        }
        Info<< "Read " << cloud.size() << " segments ("
            << IOstream::formatNames[runTime.writeFormat()]
            << ", relative tolerance " << relTol << ")" << nl;
    }

    Info<< (nFailed ? "FAILED" : "PASSED") << " (" << nFailed
        << " failures)" << nl << endl;

    return nFailed ? 1 : 0;
}


// ************************************************************************* //
