/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "matrixFractionField.H"
#include "fvcGrad.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::matrixFractionField::locate
(
    const point& x,
    const label hint
) const
{
    if (hint >= 0 && hint < mesh_.nCells())
    {
        if (mesh_.pointInCell(x, hint, polyMesh::CELL_TETS))
        {
            return hint;
        }
        for (const label nb : mesh_.cellCells()[hint])
        {
            if (mesh_.pointInCell(x, nb, polyMesh::CELL_TETS))
            {
                return nb;
            }
        }
    }
    return mesh_.findCell(x, polyMesh::CELL_TETS);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::matrixFractionField::matrixFractionField
(
    const fvMesh& mesh,
    const bool cellPoint
)
:
    mesh_(mesh),
    cellPoint_(cellPoint),
    shifts_(periodicTransforms(mesh)),
    index_(-1)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::matrixFractionField::update
(
    const volScalarField& alpha,
    const label index
)
{
    // Not registered: the solver's registry keeps only its own fields
    const IOobject io
    (
        "fiberAlpha", mesh_.time().timeName(), mesh_,
        IOobject::NO_READ, IOobject::NO_WRITE, false
    );
    interp_.clear();
    alpha_.reset
    (
        new volScalarField
        (
            io, mesh_, alpha.dimensions(), alpha.primitiveField(),
            alpha.boundaryField()
        )
    );
    grad_.reset
    (
        new volVectorField
        (
            IOobject
            (
                "fiberGradAlpha", mesh_.time().timeName(), mesh_,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            ),
            fvc::grad(alpha_())
        )
    );
    if (cellPoint_)
    {
        interp_.reset(new interpolationCellPoint<scalar>(alpha_()));
    }
    index_ = index;
}


Foam::scalar Foam::matrixFractionField::value
(
    const point& x,
    const label hint,
    vector& g
) const
{
    point at(x);
    label celli = locate(x, hint);
    label xf = -1;
    for (label k = 0; celli < 0 && k < shifts_.size(); ++k)
    {
        at = shifts_[k].map(x);
        celli = mesh_.findCell(at, polyMesh::CELL_TETS);
        xf = k;
    }
    if (celli < 0)
    {
        g = Zero;
        return 1;
    }
    g = grad_()[celli];
    if (xf >= 0)
    {
        g = shifts_[xf].rotateBack(g);
    }
    if (cellPoint_)
    {
        return interp_->interpolate(at, celli);
    }
    return alpha_()[celli] + (grad_()[celli] & (at - mesh_.C()[celli]));
}


// ************************************************************************* //
