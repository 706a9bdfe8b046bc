/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberSegment.H"
#include <limits>
#include "IOstreams.H"
#include "IOField.H"
#include "Cloud.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// The fields from fiberId_ to the end of the object, copied as one block in
// native binary streams (parallel transfer)
const std::size_t Foam::fiberSegment::sizeofFields
(
    sizeof(fiberSegment) - offsetof(fiberSegment, fiberId_)
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberSegment::fiberSegment
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    particle(mesh, is, readFields, newFormat),
    fiberId_(-1),
    segmentIndex_(-1),
    status_(0),
    hasHistory_(0),
    family_(-1),
    familyIndex_(-1),
    direction_(Zero),
    v_(Zero),
    w_(Zero),
    vHist_(Zero),
    wHist_(Zero),
    length_(0),
    diameter_(0),
    hingeAngle_(0),
    hinge_(vector::uniform(std::numeric_limits<scalar>::quiet_NaN()))
{
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is  >> fiberId_ >> segmentIndex_ >> status_ >> hasHistory_
                >> family_ >> familyIndex_ >> direction_ >> v_ >> w_
                >> vHist_ >> wHist_ >> length_ >> diameter_ >> hingeAngle_
                >> hinge_;
        }
        else if (!is.checkLabelSize<>() || !is.checkScalarSize<>())
        {
            // Written with another label or scalar size: convert each item
            is.beginRawRead();

            readRawLabel(is, &fiberId_);
            readRawLabel(is, &segmentIndex_);
            readRawLabel(is, &status_);
            readRawLabel(is, &hasHistory_);
            readRawLabel(is, &family_);
            readRawLabel(is, &familyIndex_);
            readRawScalar(is, direction_.data(), vector::nComponents);
            readRawScalar(is, v_.data(), vector::nComponents);
            readRawScalar(is, w_.data(), vector::nComponents);
            readRawScalar(is, vHist_.data(), vector::nComponents);
            readRawScalar(is, wHist_.data(), vector::nComponents);
            readRawScalar(is, &length_);
            readRawScalar(is, &diameter_);
            readRawScalar(is, &hingeAngle_);
            readRawScalar(is, hinge_.data(), vector::nComponents);

            is.endRawRead();
        }
        else
        {
            is.read(reinterpret_cast<char*>(&fiberId_), sizeofFields);
        }
    }

    is.check(FUNCTION_NAME);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- An optional field of the cloud (absent: every value def)
    template<class Type>
    void readOptional
    (
        Cloud<fiberSegment>& c,
        const word& name,
        IOField<Type>& field,
        const Type& def
    )
    {
        IOobject io(c.fieldIOobject(name, IOobject::READ_IF_PRESENT));
        if (c.size() && io.typeHeaderOk<IOField<Type>>(true))
        {
            IOField<Type> f(io, true);
            c.checkFieldIOobject(c, f);
            field.transfer(f);
        }
        else
        {
            field.setSize(c.size(), def);
        }
    }

    //- The fields that are also output: the hinge angle and the start
    //  hinge (the FiberSet's, bit for bit: the persistent data path reads
    //  it back; absent: NaN, not known)
    void readOutputFields(Cloud<fiberSegment>& c)
    {
        IOField<scalar> angle(c.fieldIOobject("hingeAngle", IOobject::NO_READ), 0);
        IOField<vector> hinge(c.fieldIOobject("startHinge", IOobject::NO_READ), 0);
        readOptional(c, "hingeAngle", angle, scalar(0));
        readOptional
        (
            c, "startHinge", hinge,
            vector::uniform(std::numeric_limits<scalar>::quiet_NaN())
        );
        label i = 0;
        for (fiberSegment& p : c)
        {
            p.hingeAngle() = angle[i];
            p.hinge() = hinge[i];
            ++i;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberSegment::readFields(Cloud<fiberSegment>& c)
{
    const bool valid = c.size();

    particle::readFields(c);

    // Required: a missing or short field stops with OpenFOAM's message
    auto required = [&c, valid](const word& name, auto& field)
    {
        using fieldType = typename std::decay<decltype(field)>::type;
        fieldType f(c.fieldIOobject(name, IOobject::MUST_READ), valid);
        c.checkFieldIOobject(c, f);
        field.transfer(f);
    };
    IOField<label> fiberId(c.fieldIOobject("fiberId", IOobject::NO_READ), 0);
    IOField<label> segmentIndex(c.fieldIOobject("segmentIndex", IOobject::NO_READ), 0);
    IOField<vector> direction(c.fieldIOobject("direction", IOobject::NO_READ), 0);
    IOField<scalar> length(c.fieldIOobject("length", IOobject::NO_READ), 0);
    IOField<scalar> diameter(c.fieldIOobject("diameter", IOobject::NO_READ), 0);
    required("fiberId", fiberId);
    required("segmentIndex", segmentIndex);
    required("direction", direction);
    required("length", length);
    required("diameter", diameter);

    // Optional (absent in fiberSeed's output): status, hinge angle, the
    // rates and the AB2 history, the split family
    auto optional = [&c, valid](const word& name, auto& field, const auto& def)
    {
        IOobject io(c.fieldIOobject(name, IOobject::READ_IF_PRESENT));
        using fieldType = typename std::decay<decltype(field)>::type;
        if (valid && io.typeHeaderOk<fieldType>(true))
        {
            fieldType f(io, valid);
            c.checkFieldIOobject(c, f);
            field.transfer(f);
        }
        else
        {
            field.setSize(c.size(), def);
        }
    };
    IOField<label> status(c.fieldIOobject("status", IOobject::NO_READ), 0);
    IOField<label> hasHistory(c.fieldIOobject("hasHistory", IOobject::NO_READ), 0);
    IOField<label> family(c.fieldIOobject("family", IOobject::NO_READ), 0);
    IOField<label> familyIndex(c.fieldIOobject("familyIndex", IOobject::NO_READ), 0);
    IOField<vector> v(c.fieldIOobject("v", IOobject::NO_READ), 0);
    IOField<vector> w(c.fieldIOobject("w", IOobject::NO_READ), 0);
    IOField<vector> vHist(c.fieldIOobject("vHist", IOobject::NO_READ), 0);
    IOField<vector> wHist(c.fieldIOobject("wHist", IOobject::NO_READ), 0);
    optional("status", status, label(0));
    optional("hasHistory", hasHistory, label(0));
    optional("family", family, label(-1));
    optional("familyIndex", familyIndex, label(-1));
    optional("v", v, vector::zero);
    optional("w", w, vector::zero);
    optional("vHist", vHist, vector::zero);
    optional("wHist", wHist, vector::zero);

    label i = 0;
    for (fiberSegment& p : c)
    {
        p.fiberId_ = fiberId[i];
        p.segmentIndex_ = segmentIndex[i];
        p.direction_ = direction[i];
        p.length_ = length[i];
        p.diameter_ = diameter[i];
        p.status_ = status[i];
        p.hasHistory_ = hasHistory[i];
        p.family_ = family[i];
        p.familyIndex_ = familyIndex[i] < 0 ? segmentIndex[i] : familyIndex[i];
        p.v_ = v[i];
        p.w_ = w[i];
        p.vHist_ = vHist[i];
        p.wHist_ = wHist[i];
        ++i;
    }
    readOutputFields(c);
}


void Foam::fiberSegment::writeFields(const Cloud<fiberSegment>& c)
{
    particle::writeFields(c);

    const label np = c.size();

    IOField<label> fiberId(c.fieldIOobject("fiberId", IOobject::NO_READ), np);
    IOField<label> segmentIndex
    (
        c.fieldIOobject("segmentIndex", IOobject::NO_READ),
        np
    );
    IOField<vector> direction
    (
        c.fieldIOobject("direction", IOobject::NO_READ),
        np
    );
    IOField<scalar> length(c.fieldIOobject("length", IOobject::NO_READ), np);
    IOField<scalar> diameter
    (
        c.fieldIOobject("diameter", IOobject::NO_READ),
        np
    );

    IOField<label> status(c.fieldIOobject("status", IOobject::NO_READ), np);
    IOField<label> hasHistory(c.fieldIOobject("hasHistory", IOobject::NO_READ), np);
    IOField<label> family(c.fieldIOobject("family", IOobject::NO_READ), np);
    IOField<label> familyIndex(c.fieldIOobject("familyIndex", IOobject::NO_READ), np);
    IOField<vector> v(c.fieldIOobject("v", IOobject::NO_READ), np);
    IOField<vector> w(c.fieldIOobject("w", IOobject::NO_READ), np);
    IOField<vector> vHist(c.fieldIOobject("vHist", IOobject::NO_READ), np);
    IOField<vector> wHist(c.fieldIOobject("wHist", IOobject::NO_READ), np);
    IOField<scalar> hingeAngle(c.fieldIOobject("hingeAngle", IOobject::NO_READ), np);
    IOField<vector> startHinge(c.fieldIOobject("startHinge", IOobject::NO_READ), np);

    label i = 0;
    for (const fiberSegment& p : c)
    {
        fiberId[i] = p.fiberId_;
        segmentIndex[i] = p.segmentIndex_;
        direction[i] = p.direction_;
        length[i] = p.length_;
        diameter[i] = p.diameter_;
        status[i] = p.status_;
        hasHistory[i] = p.hasHistory_;
        family[i] = p.family_;
        familyIndex[i] = p.familyIndex_;
        v[i] = p.v_;
        w[i] = p.w_;
        vHist[i] = p.vHist_;
        wHist[i] = p.wHist_;
        hingeAngle[i] = p.hingeAngle_;
        startHinge[i] = p.hingeKnown() ? p.hinge_ : p.startHinge();
        ++i;
    }

    fiberId.write(np > 0);
    segmentIndex.write(np > 0);
    direction.write(np > 0);
    length.write(np > 0);
    diameter.write(np > 0);
    status.write(np > 0);
    hasHistory.write(np > 0);
    family.write(np > 0);
    familyIndex.write(np > 0);
    v.write(np > 0);
    w.write(np > 0);
    vHist.write(np > 0);
    wHist.write(np > 0);
    hingeAngle.write(np > 0);
    startHinge.write(np > 0);
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Ostream& Foam::operator<<(Ostream& os, const fiberSegment& p)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const particle&>(p)
            << token::SPACE << p.fiberId_
            << token::SPACE << p.segmentIndex_
            << token::SPACE << p.status_
            << token::SPACE << p.hasHistory_
            << token::SPACE << p.family_
            << token::SPACE << p.familyIndex_
            << token::SPACE << p.direction_
            << token::SPACE << p.v_
            << token::SPACE << p.w_
            << token::SPACE << p.vHist_
            << token::SPACE << p.wHist_
            << token::SPACE << p.length_
            << token::SPACE << p.diameter_
            << token::SPACE << p.hingeAngle_
            << token::SPACE << (p.hingeKnown() ? p.hinge_ : p.startHinge());
    }
    else
    {
        os  << static_cast<const particle&>(p);
        os.write
        (
            reinterpret_cast<const char*>(&p.fiberId_),
            fiberSegment::sizeofFields
        );
    }

    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
