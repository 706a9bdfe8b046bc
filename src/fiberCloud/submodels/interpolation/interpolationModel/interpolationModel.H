/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::interpolationModel

Description
    Run-time selection of how a mesh-based flow provider (frozen,
    timeSeries, live) turns the cell fields U, Omega = curl(U)/2 and
    eta into a fiberCore::FlowSample at a fiber's sample point
    (MODEL.md "Hydrodynamics"). There is no "none": the keyword is
    optional only so that the cases written before it keep cellPoint.

    - cellPoint: interpolationCellPoint at every sample point (the point
      is located in its own cell; tet-linear between the cell-centre and
      the volPointInterpolation point values). Velocity error O(h^2) for a
      smooth field; no gradU.
    - cellCentreGradient: per segment, the values and gradient of the
      cell holding the segment's centre, u(x) = u_c + L_c (x - x_c),
      Omega, eta of that cell, gradU = L_c = fvc::grad(U)^T. No point
      location per sample point (fast); local shear error O(h).

    The flow provider locates the points (perPoint() true) or the
    segment centres (false) and calls sample() with the cell.

Usage
    In the coefficients of the flow provider:
    \verbatim
    frozenCoeffs
    {
        case            "../flow";
        time            latestTime;
        interpolation   { model cellCentreGradient; }  // cellPoint | cellCentreGradient
    }
    \endverbatim
    The form of earlier releases, interpolation cellCentreGradient;, is
    still read.

    \table
        Property      | Description                      | Required | Default
        interpolation/model | cellPoint or cellCentreGradient | no  | cellPoint
    \endtable

SourceFiles
    interpolationModel.C
    interpolationModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef interpolationModel_H
#define interpolationModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "flow/FlowField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class interpolationModel Declaration
\*---------------------------------------------------------------------------*/

class interpolationModel
{
protected:

    //- The fields (set by update)
    const volVectorField* U_;
    const volVectorField* Omega_;
    const volScalarField* eta_;


public:

    //- Runtime type information
    TypeName("interpolationModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        interpolationModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Construct from the provider's coefficients
        explicit interpolationModel(const dictionary& dict);

        //- Select by the "interpolation" entry of dict: a dictionary with
        //  "model", or a word (default cellPoint)
        static autoPtr<interpolationModel> New(const dictionary& dict);


    //- Destructor
    virtual ~interpolationModel() = default;


    // Member Functions

        //- True: each sample point is located in its own cell; false: the
        //  cell of the point's segment centre is handed to sample()
        virtual bool perPoint() const = 0;

        //- Bind to the fields (again after they changed)
        virtual void update
        (
            const volVectorField& U,
            const volVectorField& Omega,
            const volScalarField& eta
        );

        //- Sample at position at with cell celli (perPoint: the cell
        //  holding at; otherwise the segment centre's cell, at in the
        //  periodic image next to it)
        virtual void sample
        (
            const point& at,
            const label celli,
            fiberCore::FlowSample& s
        ) const = 0;

        //- Sample at position at if it lies in cell celli (the fast path
        //  of a located point: no cell search); false, s unchanged: not
        //  known to be in celli (then locate it and call sample). The
        //  default knows nothing
        virtual bool sampleInCell
        (
            const point& at,
            const label celli,
            fiberCore::FlowSample& s
        ) const
        {
            return false;
        }

        //- The values of cell celli (a point outside the domain)
        void cellValue(const label celli, fiberCore::FlowSample& s) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
