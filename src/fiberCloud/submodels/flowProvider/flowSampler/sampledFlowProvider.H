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
    provider makes sampler_ in its constructor and clears it in its
    destructor before the mesh it points into.

\*---------------------------------------------------------------------------*/

#ifndef sampledFlowProvider_H
#define sampledFlowProvider_H

#include "flowProviderModel.H"
#include "flowSampler.H"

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
