/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::freeSurfaceModels::alphaProjection

Description
    The alpha1 = 0.5 iso-surface of a two-phase flow as a free surface
    that the fibers do not cross (docs/model.md "Fibers at a free
    surface"): a position constraint applied after each fiber's step.

    After fiber f's step to time t, alpha1 is sampled at its segment
    centres c_k = x_k + (l_k/2) p_k (flowProviderModel::matrixFractionAt:
    the provider's interpolation at time t). While the lowest, alpha_m at
    segment m, is below 0.5 the whole fiber is translated rigidly by one
    Newton step along the cell gradient g of alpha1 there,
        delta = (alphaTarget - alpha_m) g/|g|^2,
    which puts c_m on the alphaTarget iso-surface of the linearised field;
    repeated (at most maxIterations) until every centre has alpha1 >= 0.5.
    A rigid translation keeps the shape, the lengths, the directions and
    the closed chain; the rates (v, w and the Adams-Bashforth history) are
    the step's: the free surface is a constraint on the position (the
    normal displacement that would take a centre out of the matrix is
    taken back), not a force. A fiber that cannot be brought back (no
    gradient: a centre deep in the gas, i.e. seeded there; or still below
    0.5 after maxIterations) stops the run, naming it.

    The constraint acts on the fibers' centres only; a segment end may
    reach past the surface by up to l/2 (the surface is seen at the
    scale of the flow mesh: alpha1 is smeared over ~3 cells).

Usage
    \verbatim
    freeSurface
    {
        model       alphaProjection;
        alphaProjectionCoeffs
        {
            alphaTarget     0.501;  // optional, in (0.5, 1]
            maxIterations   20;     // optional, >= 1
        }
    }
    \endverbatim

    \table
        Property      | Description                            | Required | Default
        alphaTarget   | alpha1 a projected centre is put on    | no       | 0.501
        maxIterations | Newton steps per fiber and step        | no       | 20
    \endtable

SourceFiles
    alphaProjection.C

\*---------------------------------------------------------------------------*/

#ifndef freeSurfaceModels_alphaProjection_H
#define freeSurfaceModels_alphaProjection_H

#include "freeSurfaceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace freeSurfaceModels
{

/*---------------------------------------------------------------------------*\
                       Class alphaProjection Declaration
\*---------------------------------------------------------------------------*/

class alphaProjection
:
    public freeSurfaceModel
{
    // Private data

        //- alpha1 a projected centre is put on (linearised)
        const scalar alphaTarget_;

        //- Newton steps per fiber and step
        const label maxIterations_;


    // Private Member Functions

        //- Stop: fiber f cannot be brought back into the matrix
        void stop
        (
            const fiberCore::FiberSet& fibers,
            const int f,
            const int k,
            const scalar alpha,
            const vector& g,
            const scalar t
        ) const;


public:

    //- Runtime type information
    TypeName("alphaProjection");


    //- Construct from the "freeSurface" dictionary
    explicit alphaProjection(const dictionary& dict);

    bool active() const override
    {
        return true;
    }

    scalar constrain
    (
        fiberCore::FiberSet& fibers,
        const int f,
        const labelUList& cells,
        const flowProviderModel& flow,
        const scalar t
    ) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace freeSurfaceModels
} // End namespace Foam

#endif

// ************************************************************************* //
