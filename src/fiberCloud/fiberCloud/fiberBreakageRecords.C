/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberBreakageRecords.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberBreakageRecords::fiberBreakageRecords
(
    const Time& runTime,
    const word& cloudName
)
:
    runTime_(runTime),
    cloudName_(cloudName)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::fiberBreakageRecords::path() const
{
    return
        runTime_.globalPath()/"postProcessing"/cloudName_
       /runTime_.timeName(runTime_.startTime().value())/"breakage.csv";
}


void Foam::fiberBreakageRecords::write
(
    const std::vector<fiberCore::HingeCut>& cuts,
    const scalar t
)
{
    if (!Pstream::master() || cuts.empty())
    {
        return;
    }
    if (!file_)
    {
        const fileName p(path());
        mkDir(p.path());
        file_.reset(new OFstream(p));
        file_()
            << "time,parentId,childId0,childId1,hinge,theta,thetaCrit,x,y,z"
            << nl;
        file_().precision(17);
    }
    OFstream& os = file_();
    for (const fiberCore::HingeCut& c : cuts)
    {
        os  << t << ',' << c.parentId << ',' << c.childIds[0] << ','
            << c.childIds[1] << ',' << c.hinge << ',' << c.theta << ','
            << c.thetaCrit << ',' << c.x.x() << ',' << c.x.y() << ','
            << c.x.z() << nl;
    }
    os.flush();
}


// ************************************************************************* //
