/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberCloudFunctionObject.H"
#include "addToRunTimeSelectionTable.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(fiberCloudFunctionObject, 0);
    addToRunTimeSelectionTable
    (
        functionObject,
        fiberCloudFunctionObject,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::fiberCloudFunctionObject::fiberCloudFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict)
{
    // FatalIOError, not FatalError: functionObjectList turns a FatalError
    // of a construction into a warning and runs the solver without us
    const dictionary& ddt = mesh_.schemesDict().subDict("ddtSchemes");
    for (const word key : {"default", "ddt(U)"})
    {
        if (ddt.found(key) && word(ddt.lookup(key)[0].wordToken())
            == "steadyState")
        {
            FatalIOErrorInFunction(dict)
                << "Function object " << name << " (type fiberCloud) needs"
                << " a transient solver: ddtSchemes " << key << " of "
                << mesh_.time().caseSystem()/"fvSchemes" << " is steadyState"
                << " (application "
                << runTime.controlDict().getOrDefault<word>("application", "?")
                << ")." << nl
                << "For fibers in a steady flow, run fiberFoam in a fiber"
                << " case with flowProvider frozen on the converged result"
                << " (frozenCoeffs { case \"<this case>\"; time latestTime; })"
                << exit(FatalIOError);
        }
    }

    const word cloudName
    (
        dict.getOrDefault<word>("cloud", fiberCloud::defaultName)
    );
    const IOdictionary props
    (
        IOobject
        (
            cloudName + "Properties",
            mesh_.time().constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    const word provider
    (
        props.subDict("flowProvider").get<word>("model")
    );
    if (provider != "live")
    {
        FatalIOErrorInFunction(props.subDict("flowProvider"))
            << "Function object " << name << " (type fiberCloud): keyword"
            << " model of flowProvider is " << provider << "; inside a"
            << " solver the fibers sample the solver's fields: use live"
            << exit(FatalIOError);
    }

    cloud_.reset(new fiberCloud(mesh_, cloudName, true, true));
    // Written by write(), after the step: the solver writes its time
    // before the function objects run
    cloud_->writeOpt() = IOobject::NO_WRITE;
    Info<< "fiberCloud " << cloud_->name() << " (function object " << name
        << "): " << cloud_->nFibers() << " fibers, "
        << returnReduce(cloud_->size(), sumOp<label>()) << " segments"
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::fiberCloudFunctionObject::execute()
{
    cloud_->evolve();
    return true;
}


bool Foam::functionObjects::fiberCloudFunctionObject::write()
{
    if (time_.writeTime())
    {
        cloud_->regIOobject::write();
    }
    return true;
}


// ************************************************************************* //
