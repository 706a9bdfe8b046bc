/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::flowProviderModels::frozen

Description
    A steady flow read once from a time of a separate flow case (e.g. a
    converged simpleFoam run): its mesh, U, and its viscosity from its
    constant/transportProperties through singlePhaseTransportModel
    (Newtonian, BirdCarreau, CrossPowerLaw, ...: nu evaluated once at the
    read U), eta = rho nu; Omega = fvc::curl(U)/2 computed once.

    Sampling (interpolation "cellPoint", interpolationCellPoint): each
    point is located in a cell of the flow mesh by a face walk
    (meshSearch::findCell with a seed) starting from the cell of the
    fiber's first segment for the first sample point of a fiber, and from
    the previous sample point's cell after that (the samples run along the
    chain, so each walk is a few cells). When the walk fails (a local
    minimum at a concave boundary) the octree search takes over. The
    values are then the tet-linear interpolation of the cell and point
    values (exact for a linear field whose point values are exact). The
    segment cell is a valid seed only when the fiber case's mesh is the
    flow case's mesh (the fiber case uses a copy of its polyMesh); a
    different mesh is allowed, its points are then located by octree
    search only.

    A sample point outside the flow domain is first shifted back across
    the translational cyclic pairs of the flow mesh (fibers are kept
    unwrapped across periodic boundaries, see periodicShifts.H); if it is
    still outside (a bead of a fiber touching a wall) it takes the values
    of the nearest cell centre, and the count is reported in the cloud's
    progress line.

Usage
    \verbatim
    flowProvider
    {
        model       frozen;
        frozenCoeffs
        {
            case        "../couette";   // relative to this case
            time        latestTime;     // or a time value, e.g. 500
            U           U;              // optional, field name
        }
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        case     | flow case directory (absolute or relative to the fiber case) | yes |
        time     | latestTime or a time of the flow case | yes     |
        U        | name of the velocity field            | no      | U
    \endtable

SourceFiles
    frozen.C

\*---------------------------------------------------------------------------*/

#ifndef flowProviderModels_frozen_H
#define flowProviderModels_frozen_H

#include "flowProviderModel.H"
#include "Time.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "interpolationCellPoint.H"
#include "meshSearch.H"
#include "singlePhaseTransportModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{

/*---------------------------------------------------------------------------*\
                           Class frozen Declaration
\*---------------------------------------------------------------------------*/

class frozen
:
    public flowProviderModel
{
    // Private data

        //- The flow case directory
        fileName caseDir_;

        //- The flow case's time and mesh
        autoPtr<Time> time_;
        autoPtr<fvMesh> flowMesh_;

        //- Fields on the flow mesh
        autoPtr<volVectorField> U_;
        autoPtr<surfaceScalarField> phi_;
        autoPtr<singlePhaseTransportModel> transport_;
        autoPtr<volVectorField> Omega_;
        autoPtr<volScalarField> eta_;

        //- Interpolators
        autoPtr<interpolationCellPoint<vector>> UInterp_;
        autoPtr<interpolationCellPoint<vector>> OmegaInterp_;
        autoPtr<interpolationCellPoint<scalar>> etaInterp_;

        //- Point location on the flow mesh
        autoPtr<meshSearch> search_;

        //- The fiber case's cells are the flow mesh's cells
        bool sameMesh_;

        //- Translations of the flow mesh's periodic (cyclic) pairs
        List<vector> shifts_;

        //- Seed of the next sample() (flow mesh cell, -1: none)
        mutable label seed_;

        //- Sample points found outside the flow domain
        mutable label nOutside_;


    // Private Member Functions

        //- Select the flow case's time from the "time" entry
        void setFlowTime();


public:

    //- Runtime type information
    TypeName("frozen");


    //- Construct from the "flowProvider" dictionary
    frozen(const dictionary& dict, const fvMesh& mesh, const scalar rho);


    //- Destructor
    virtual ~frozen();


    // Member Functions

        void setSeedCell(const label celli) const override
        {
            seed_ = sameMesh_ ? celli : -1;
        }

        label nOutside() const override
        {
            return nOutside_;
        }

        void sample
        (
            const fiberCore::Vector3* x,
            int n,
            double t,
            fiberCore::FlowSample* out
        ) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace flowProviderModels
} // End namespace Foam

#endif

// ************************************************************************* //
