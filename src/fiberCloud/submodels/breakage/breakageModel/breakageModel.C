/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "breakageModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(breakageModel, 0);
    defineRunTimeSelectionTable(breakageModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::breakageModel::breakageModel(const dictionary& dict, const word& type)
:
    coeffs_(dict.subOrEmptyDict(type + "Coeffs"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::breakageModel::breakAndRecord
(
    fiberCore::FiberSet& fibers,
    const label step,
    std::vector<fiberCore::HingeCut>& cuts
) const
{
    const std::vector<long> ids(fibers.id);
    const std::vector<int> offsets(fibers.segOffset);
    const label n = breakFibers(fibers, step);
    if (n > 0)
    {
        fiberCore::findCuts(ids, offsets, fibers, cuts);
    }
    return n;
}

// ************************************************************************* //
