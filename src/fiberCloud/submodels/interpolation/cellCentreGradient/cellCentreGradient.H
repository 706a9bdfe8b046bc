/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::interpolationModels::cellCentreGradient

Description
    The fast mode: per segment, the flow is the linear field of the cell
    that holds the segment's centre,
        u(x) = u_c + L_c (x - x_c),   L_c = (fvc::grad(U))^T_c,
    (OpenFOAM's grad(U)_ij = du_j/dx_i, the core's L_ij = du_i/dx_j),
    with Omega and eta of that cell and gradU = L_c (hasGradU). The sample
    points need no cell location of their own: the cloud's particle (the
    segment) already knows its cell. Gauss-linear grad(U) on a uniform
    mesh is exact at the centres for a quadratic field, so the sampled
    local shear is the shear at the cell centre: its error is
    u'' (y_seg - y_c), O(h), and the velocity's O(h^2) at the segment
    centre. The cell centre, U, grad(U), Omega and eta of every cell are
    copied into one packed array at update (the flow is read there; a
    frozen flow never again).

Usage
    \verbatim
    interpolation   cellCentreGradient;
    \endverbatim

SourceFiles
    cellCentreGradient.C

\*---------------------------------------------------------------------------*/

#ifndef interpolationModels_cellCentreGradient_H
#define interpolationModels_cellCentreGradient_H

#include "interpolationModel.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace interpolationModels
{

/*---------------------------------------------------------------------------*\
                      Class cellCentreGradient Declaration
\*---------------------------------------------------------------------------*/

class cellCentreGradient
:
    public interpolationModel
{
    //- What sample() reads of one cell, packed (made at update): one
    //  cache-line run per sample instead of five fields
    struct cellData
    {
        vector C;
        vector U;
        tensor G;       // fvc::grad(U): G_ij = du_j/dx_i
        vector Omega;
        scalar eta;
    };

    std::vector<cellData> cells_;


public:

    //- Runtime type information
    TypeName("cellCentreGradient");

    //- Construct from the provider's coefficients
    explicit cellCentreGradient(const dictionary& dict);

    //- Destructor
    virtual ~cellCentreGradient() = default;


    // Member Functions

        bool perPoint() const override
        {
            return false;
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
