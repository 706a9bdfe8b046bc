/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::flowProviderModels::sampledFlowProvider

Description
    The part that the mesh-based flow providers (frozen, timeSeries, live)
    share: a flowSampler that locates sample points on the flow mesh, and
    the fiber and outside-point bookkeeping forwarded to it. A derived
    provider makes sampler_ in its constructor (makeSampler) and clears it
    in its destructor before the mesh it points into.

    Coverage of a separate flow case (frozen, timeSeries: see
    flowSampler): the meshes' bounding boxes must overlap, and at most
    maxOutsideShare (optional keyword of the \<model\>Coeffs, default
    0.5, 1 turns the check off) of the segment centres at start-up and of
    the samples of a step may lie in the fiber case's mesh and outside
    the flow mesh.

\*---------------------------------------------------------------------------*/

#ifndef sampledFlowProvider_H
#define sampledFlowProvider_H

#include "flowProviderModel.H"
#include "flowSampler.H"
#include "checkedScalarEntry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace flowProviderModels
{

/*---------------------------------------------------------------------------*\
                     Class sampledFlowProvider Declaration
\*---------------------------------------------------------------------------*/

class sampledFlowProvider
:
    public flowProviderModel
{
protected:

    //- Point location on the flow mesh
    autoPtr<flowSampler> sampler_;

    //- Make sampler_ on flowMesh (of the flow case caseDir) and check
    //  that it covers the fibers
    void makeSampler(const fvMesh& flowMesh, const fileName& caseDir)
    {
        const scalar share = checkedScalarEntry::getOrDefault
        (
            coeffs_, "maxOutsideShare", 0.5, checkedScalarEntry::fraction(),
            "the largest share of the fiber segments and of a step's flow"
            " samples that may lie in the fiber case's mesh but outside the"
            " flow mesh (1: no check)"
        );
        sampler_.reset
        (
            new flowSampler
            (
                flowMesh, mesh_, share, "the flow case " + caseDir,
                "keyword maxOutsideShare of " + coeffs_.name()
            )
        );
        sampler_->checkCoverage(coeffs_);
    }

    //- How the samples find their cells in this run, for the log (every
    //  processor calls it: a reduction in a parallel run); part: the
    //  processor part of the flow case read (flowCaseParts.H), or empty
    string samplePath(const word& part) const
    {
        if (!Pstream::parRun())
        {
            return sampler_->sameMesh() ? "the fiber case's mesh"
              : "not the fiber case's mesh (octree search)";
        }
        const bool mapped =
            returnReduce(sampler_->mappedCells(), andOp<bool>());
        const bool same = returnReduce(sampler_->sameMesh(), andOp<bool>());
        if (!part.empty())
        {
            return "each processor reads its processorN part, decomposed"
                " like the fiber case: the segments' own cells, no search";
        }
        if (mapped)
        {
            return "every processor reads the whole flow case, the fiber"
                " case's cells mapped onto it by cellProcAddressing (no"
                " search)";
        }
        return same ? "every processor reads the whole flow case, on the"
            " fiber case's mesh"
          : "every processor reads the whole flow case, octree search (its"
            " mesh is not the fiber case's undecomposed mesh, or a"
            " processor has no cellProcAddressing)";
    }


public:

    //- Construct from the concern's dictionary and the model name
    sampledFlowProvider
    (
        const dictionary& dict,
        const word& type,
        const fvMesh& mesh,
        const scalar rho
    )
    :
        flowProviderModel(dict, type, mesh, rho)
    {}


    // Member Functions

        void setFiber
        (
            const labelUList& cells,
            const fiberCore::Vector3* x,
            const fiberCore::Vector3* p,
            const double* l
        ) const override
        {
            sampler_->setFiber(cells, x, p, l);
        }

        label nOutside() const override
        {
            return sampler_->nOutside();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace flowProviderModels
} // End namespace Foam

#endif

// ************************************************************************* //
