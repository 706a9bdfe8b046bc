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

    Fast path (sampleInCell): the point is tried in the tets of the cell
    of the previous sample point first, with the test and the arithmetic
    of cellPointWeight::findTetrahedron and
    interpolationCellPoint::interpolate (same tets in the same order, same
    tolerance): where the point lies in that cell the sample is the one of
    the search path bit for bit, without the face walk's point-in-cell
    test (a second tet search) and without the tet lists the two allocate
    per point. Elsewhere the flow provider locates the point and calls
    sample().
    Exact for a linear field whose point values are exact; for a smooth
    field the velocity error is O(h^2) and its gradient (the local shear
    inside one tet) O(h), with zero mean over a cell. gradU is not
    provided.

    Tet cache: what the fast path's test needs of a cell's tets is made
    the first time a point is tried in that cell and kept (the mesh does
    not move): per tet the inverse of the edge matrix, inv(t, det t), of
    tetrahedron::pointToBarycentric, |det t|/V_cell, and the face
    triangle's point labels. The barycentric coordinates are then the
    same product, (inv t) & (x - d), as pointToBarycentric's, so the
    cached test and weights are those of the uncached one bit for bit.
    About 1.1 kB per hexahedral cell tried (12 tets of 96 bytes).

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
#include <vector>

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
    //- interpolationCellPoint with its point values at hand (the fast
    //  path's interpolation, the arithmetic of interpolate(cpw))
    template<class Type>
    class interpolator
    :
        public interpolationCellPoint<Type>
    {
    public:

        explicit interpolator
        (
            const GeometricField<Type, fvPatchField, volMesh>& psi
        )
        :
            interpolationCellPoint<Type>(psi)
        {}

        Type interpolate
        (
            const barycentric& w,
            const triFace& fv,
            const label celli
        ) const
        {
            Type t = this->psi_[celli]*w[0];
            t += this->psip_[fv[0]]*w[1];
            t += this->psip_[fv[1]]*w[2];
            t += this->psip_[fv[2]]*w[3];
            return t;
        }

        using interpolationCellPoint<Type>::interpolate;
    };

    //- One tet of a cell (cellPointWeight's decomposition) for the test
    struct cachedTet
    {
        //- inv(t, det t) of tetrahedron::pointToBarycentric
        tensor invT;

        //- |det t|/V_cell (the test's degeneracy measure)
        scalar detRel;

        //- The face triangle's points (fv[2] is the tet's point d)
        triFace fv;

        //- |det t| < SMALL: pointToBarycentric's quarter weights
        bool degenerate;
    };

    //- Per cell, the first of its tets in tets_ (-1: not made yet) and
    //  their count
    mutable std::vector<label> tetStart_;
    mutable std::vector<label> tetCount_;

    //- The tets of the cells tried so far
    mutable std::vector<cachedTet> tets_;

    //- The mesh the cache was made for
    mutable const polyMesh* cacheMesh_;

    //- The cached tets of celli (made on first use)
    const cachedTet* cellTets(const label celli, label& n) const;

    //- Interpolators (point values made at update)
    autoPtr<interpolator<vector>> UInterp_;
    autoPtr<interpolator<vector>> OmegaInterp_;
    autoPtr<interpolator<scalar>> etaInterp_;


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

        bool sampleInCell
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
