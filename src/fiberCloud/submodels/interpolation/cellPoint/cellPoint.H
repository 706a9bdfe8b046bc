/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::interpolationModels::cellPoint

Description
    interpolationCellPoint of U, Omega and eta at every sample point, with
    one cellPointWeight per point: the tet of the cell (cell centre, face
    base point, two face points) that holds the point, linear in the tet
    between the cell value and the volPointInterpolation point values.
    Exact for a linear field whose point values are exact; for a smooth
    field the velocity error is O(h^2) and its gradient (the local shear
    inside one tet) O(h), with zero mean over a cell. gradU is not
    provided.

Usage
    \verbatim
    interpolation   cellPoint;
    \endverbatim

SourceFiles
    cellPoint.C

\*---------------------------------------------------------------------------*/

#ifndef interpolationModels_cellPoint_H
#define interpolationModels_cellPoint_H

#include "interpolationModel.H"
#include "interpolationCellPoint.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace interpolationModels
{

/*---------------------------------------------------------------------------*\
                          Class cellPoint Declaration
\*---------------------------------------------------------------------------*/

class cellPoint
:
    public interpolationModel
{
    //- Interpolators (point values made at update)
    autoPtr<interpolationCellPoint<vector>> UInterp_;
    autoPtr<interpolationCellPoint<vector>> OmegaInterp_;
    autoPtr<interpolationCellPoint<scalar>> etaInterp_;


public:

    //- Runtime type information
    TypeName("cellPoint");

    //- Construct from the provider's coefficients
    explicit cellPoint(const dictionary& dict);

    //- Destructor
    virtual ~cellPoint() = default;


    // Member Functions

        bool perPoint() const override
        {
            return true;
        }

        void update
        (
            const volVectorField& U,
            const volVectorField& Omega,
            const volScalarField& eta
        ) override;

        void sample
        (
            const point& at,
            const label celli,
            fiberCore::FlowSample& s
        ) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace interpolationModels
} // End namespace Foam

#endif

// ************************************************************************* //
