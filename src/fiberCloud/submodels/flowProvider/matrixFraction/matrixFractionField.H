/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::matrixFractionField

Description
    The matrix phase's volume fraction alpha1 of one time level of a
    two-phase flow, interpolated at points as the flow provider
    interpolates the flow (docs/model.md "Fibers at a free surface"):
    - cellPoint: interpolationCellPoint<scalar> at the point (tet-linear
      between the cell centre and the volPointInterpolation point values);
    - cellCentreGradient: alpha_c + grad(alpha)_c . (x - x_c) of the cell
      holding the point (not clipped: the linear reconstruction is what
      the free-surface rule projects on).
    The gradient returned is the cell gradient grad(alpha)_c
    (fvc::grad, Gauss linear) in both modes: the direction of the
    free-surface projection.

    The level holds its own copies (alpha, its gradient and the point
    values), made by update(); index() names the time level it holds (the
    provider's bookkeeping). A point is located from a hint cell (the
    cell itself, then its neighbours), else by the mesh's octree, then
    mapped by the cyclic transforms (the chains are unwrapped; across a
    rotational pair the gradient is rotated back). A point outside the
    mesh even then gives alpha1 = 1 and a zero gradient (the cloud handles
    fibers outside: parked or beyond an outlet).

SourceFiles
    matrixFractionField.C

\*---------------------------------------------------------------------------*/

#ifndef matrixFractionField_H
#define matrixFractionField_H

#include "volFields.H"
#include "interpolationCellPoint.H"
#include "periodicShifts.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class matrixFractionField Declaration
\*---------------------------------------------------------------------------*/

class matrixFractionField
{
    // Private data

        const fvMesh& mesh_;

        //- cellPoint (true) or cellCentreGradient (false)
        const bool cellPoint_;

        //- The mesh's cyclic transforms
        const List<periodicTransform> shifts_;

        //- Own copies of alpha1 and its cell gradient
        autoPtr<volScalarField> alpha_;
        autoPtr<volVectorField> grad_;

        //- The cellPoint interpolation (cellPoint only)
        autoPtr<interpolationCellPoint<scalar>> interp_;

        //- The provider's name of the level held (-1: none)
        label index_;


    // Private Member Functions

        //- The cell holding x, from hint (-1: none); -1 outside
        label locate(const point& x, const label hint) const;


public:

    // Constructors

        //- Construct on mesh, interpolating by cellPoint or by the cell
        //  centre values and gradients
        matrixFractionField(const fvMesh& mesh, const bool cellPoint);


    // Member Functions

        //- Hold a copy of alpha (its gradient, point values) as level
        //  index
        void update(const volScalarField& alpha, const label index);

        //- The level held (-1: none)
        label index() const
        {
            return index_;
        }

        //- alpha1 at x (cell hint, -1: none) and its cell gradient g;
        //  outside the mesh 1 and a zero gradient
        scalar value(const point& x, const label hint, vector& g) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
