/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberSegment.H"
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
    direction_(Zero),
    length_(0),
    diameter_(0)
{
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is  >> fiberId_ >> segmentIndex_ >> direction_
                >> length_ >> diameter_;
        }
        else if (!is.checkLabelSize<>() || !is.checkScalarSize<>())
        {
            // Written with another label or scalar size: convert each item
            is.beginRawRead();

            readRawLabel(is, &fiberId_);
            readRawLabel(is, &segmentIndex_);
            readRawScalar(is, direction_.data(), vector::nComponents);
            readRawScalar(is, &length_);
            readRawScalar(is, &diameter_);

            is.endRawRead();
        }
        else
        {
            is.read(reinterpret_cast<char*>(&fiberId_), sizeofFields);
        }
    }

    is.check(FUNCTION_NAME);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberSegment::readFields(Cloud<fiberSegment>& c)
{
    const bool valid = c.size();

    particle::readFields(c);

    IOField<label> fiberId(c.fieldIOobject("fiberId", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, fiberId);

    IOField<label> segmentIndex
    (
        c.fieldIOobject("segmentIndex", IOobject::MUST_READ),
        valid
    );
    c.checkFieldIOobject(c, segmentIndex);

    IOField<vector> direction
    (
        c.fieldIOobject("direction", IOobject::MUST_READ),
        valid
    );
    c.checkFieldIOobject(c, direction);

    IOField<scalar> length(c.fieldIOobject("length", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, length);

    IOField<scalar> diameter
    (
        c.fieldIOobject("diameter", IOobject::MUST_READ),
        valid
    );
    c.checkFieldIOobject(c, diameter);

    label i = 0;
    for (fiberSegment& p : c)
    {
        p.fiberId_ = fiberId[i];
        p.segmentIndex_ = segmentIndex[i];
        p.direction_ = direction[i];
        p.length_ = length[i];
        p.diameter_ = diameter[i];
        ++i;
    }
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

    label i = 0;
    for (const fiberSegment& p : c)
    {
        fiberId[i] = p.fiberId_;
        segmentIndex[i] = p.segmentIndex_;
        direction[i] = p.direction_;
        length[i] = p.length_;
        diameter[i] = p.diameter_;
        ++i;
    }

    fiberId.write(np > 0);
    segmentIndex.write(np > 0);
    direction.write(np > 0);
    length.write(np > 0);
    diameter.write(np > 0);
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Ostream& Foam::operator<<(Ostream& os, const fiberSegment& p)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const particle&>(p)
            << token::SPACE << p.fiberId_
            << token::SPACE << p.segmentIndex_
            << token::SPACE << p.direction_
            << token::SPACE << p.length_
            << token::SPACE << p.diameter_;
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
