/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberEulerianFields.H"
#include "fiberCloud.H"
#include "zeroGradientFvPatchFields.H"
#include "HashSet.H"
#include "cpuTimeCxx.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::fiberEulerianFields::fieldType>
Foam::fiberEulerianFields::fieldTypeNames
({
    { fieldType::orientation, "fiberA" },
    { fieldType::volumeFraction, "fiberVolumeFraction" },
});

const Foam::word Foam::fiberEulerianFields::keyword("eulerianFields");


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::word Foam::fiberEulerianFields::fieldName
(
    const fieldType f,
    const word& cloudName
)
{
    const word& base = fieldTypeNames[f];
    return cloudName == fiberCloud::defaultName
        ? base : word(base + '.' + cloudName);
}


Foam::wordList Foam::fiberEulerianFields::select(const dictionary& dict)
{
    const wordList listed(dict.getOrDefault<wordList>(keyword, wordList()));
    wordList selected;
    wordHashSet seen;
    for (const word& name : listed)
    {
        if (!fieldTypeNames.found(name))
        {
            FatalIOErrorInFunction(dict)
                << "keyword " << keyword << ": unknown field " << name
                << "; valid fields are " << fieldTypeNames.sortedToc()
                << exit(FatalIOError);
        }
        if (seen.insert(name))
        {
            selected.append(name);
        }
    }
    return selected;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberEulerianFields::fiberEulerianFields(const fiberCloud& cloud)
:
    A_
    (
        IOobject
        (
            fieldName(fieldType::orientation, cloud.name()),
            cloud.mesh().time().timeName(),
            cloud.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        cloud.mesh(),
        dimensionedSymmTensor(dimless, Zero),
        zeroGradientFvPatchSymmTensorField::typeName
    ),
    volumeFraction_
    (
        IOobject
        (
            fieldName(fieldType::volumeFraction, cloud.name()),
            cloud.mesh().time().timeName(),
            cloud.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        cloud.mesh(),
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    cellLength_(cloud.mesh().nCells(), Zero),
    fiberVolume_(0),
    meanA_(Zero),
    nOccupied_(0)
{
    symmTensorField& A = A_.primitiveFieldRef();
    scalarField& alpha = volumeFraction_.primitiveFieldRef();

    for (const fiberSegment& seg : cloud)
    {
        const label celli = seg.cell();
        const scalar l = seg.length();
        const scalar v =
            0.25*constant::mathematical::pi*sqr(seg.diameter())*l;
        A[celli] += l*sqr(seg.direction());
        cellLength_[celli] += l;
        alpha[celli] += v;
        fiberVolume_ += v;
    }

    // The fiber-length-weighted domain mean of fiberA, before the
    // division: sum_c L_c A_c / sum_c L_c = sum_s l_s p_s p_s / sum l_s
    const scalar sumCellLength = gSum(cellLength_);
    if (sumCellLength > 0)
    {
        meanA_ = gSum(A)/sumCellLength;
    }
    forAll(cellLength_, celli)
    {
        if (cellLength_[celli] > 0)
        {
            A[celli] /= cellLength_[celli];
            ++nOccupied_;
        }
    }
    alpha /= cloud.mesh().V();
    A_.correctBoundaryConditions();
    volumeFraction_.correctBoundaryConditions();

    reduce(fiberVolume_, sumOp<scalar>());
    reduce(nOccupied_, sumOp<label>());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberEulerianFields::write(const wordList& selected) const
{
    for (const word& name : selected)
    {
        switch (fieldTypeNames[name])
        {
            case fieldType::orientation:
                A_.write();
                break;
            case fieldType::volumeFraction:
                volumeFraction_.write();
                break;
        }
    }
}




void Foam::fiberEulerianFields::write
(
    const fiberCloud& cloud,
    const wordList& selected
)
{
    cpuTimeCxx timer;   // std::clock: microseconds (cpuTime ticks at 10 ms)
    const fiberEulerianFields fields(cloud);
    fields.write(selected);

    Info<< "fiberCloud " << cloud.name() << ": wrote";
    for (const word& name : selected)
    {
        Info<< ' ' << fieldName(fieldTypeNames[name], cloud.name());
    }
    Info<< " (" << fields.nOccupied() << " cells with fibers, fiber volume "
        << fields.fiberVolume() << " m^3, CPU " << timer.cpuTimeIncrement()
        << " s)" << endl;
}


// ************************************************************************* //
