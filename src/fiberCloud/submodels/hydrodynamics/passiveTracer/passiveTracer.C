/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "passiveTracer.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace hydrodynamicsModels
{
    defineTypeNameAndDebug(passiveTracer, 0);
    addToRunTimeSelectionTable(hydrodynamicsModel, passiveTracer, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hydrodynamicsModels::passiveTracer::passiveTracer(const dictionary& dict)
:
    hydrodynamicsModel(dict, typeName)
{
    // The cloud's dictionary holds the contact concern next to this one
    const dictionary& cloud = dict.parent();
    const dictionary* contact = cloud.findDict("contact", keyType::LITERAL);
    if (contact && contact->getOrDefault<word>("model", "none") != "none")
    {
        WarningInFunction
            << "hydrodynamics passiveTracer in " << cloud.name() << " with"
            << " contact model " << contact->get<word>("model") << ": the"
            << " tracers are advected with the flow, contact, wall and"
            << " friction loads do not act on them" << endl;
    }
    Info<< "        passiveTracer: hinges advected with the flow, no solve"
        << endl;
}


// ************************************************************************* //
