/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberEulerianFields

Description
    The Eulerian fields of a fiber cloud on its mesh (MODEL.md "Orientation
    measures"), computed in one pass over the segments. Each segment s
    (direction p_s, length l_s, diameter d_s) belongs to the cell of its
    centre (the particle's cell):

      - fiberA (volSymmTensorField): A_c = sum_s l_s p_s p_s / sum_s l_s
        over the segments of cell c; zero in cells without a segment;
      - fiberVolumeFraction (volScalarField):
        alpha_c = sum_s (pi/4) d_s^2 l_s / V_c.

    A segment counts as a cylinder of its axis length, not as a capsule
    (at an interior hinge the caps of two segments overlap in a full
    sphere; the cylinders add up to (pi/4) d^2 L, the fiber as a bent
    cylinder of its contour length L). The whole segment goes to the cell
    of its centre, so sum_c alpha_c V_c is the total fiber volume (to
    round-off) but the field is blocky where segments are longer than the
    cells. Both fields have zeroGradient boundaries (for display). Each
    processor fills its own cells.

    Field names: the base names above for the cloud named fiberCloud (the
    default, the only cloud of fiberFoam), <base>.<cloudName> for any other
    cloud, so that two clouds (two fiberCloud function objects) writing
    into one case never overwrite each other's fields.

    Used by fiberPostProcess (on a written cloud) and by fiberCloud at its
    write times (keyword eulerianFields of constant/<cloud>Properties, see
    select()). Constructing the object computes the fields; it holds no
    state between write times.

Usage
    \verbatim
    eulerianFields  (fiberA fiberVolumeFraction);   // default: ()
    \endverbatim
    \verbatim
    const fiberEulerianFields fields(cloud);        // compute
    fields.write(fiberEulerianFields::select(dict));// or fields.A().write()
    fiberEulerianFields::write(cloud, selected);    // both, and a log line
    \endverbatim

SourceFiles
    fiberEulerianFields.C

\*---------------------------------------------------------------------------*/

#ifndef fiberEulerianFields_H
#define fiberEulerianFields_H

#include "volFields.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;

/*---------------------------------------------------------------------------*\
                     Class fiberEulerianFields Declaration
\*---------------------------------------------------------------------------*/

class fiberEulerianFields
{
public:

    //- The fields
    enum class fieldType
    {
        orientation,        //!< fiberA
        volumeFraction      //!< fiberVolumeFraction
    };

    //- Their base names: fiberA, fiberVolumeFraction
    static const Enum<fieldType> fieldTypeNames;

    //- The keyword of the selection in constant/<cloud>Properties
    static const word keyword;


private:

    // Private data

        //- fiberA
        volSymmTensorField A_;

        //- fiberVolumeFraction
        volScalarField volumeFraction_;

        //- Sum of the segment lengths per cell [m]
        scalarField cellLength_;

        //- Total fiber volume sum_s (pi/4) d_s^2 l_s (all processors) [m^3]
        scalar fiberVolume_;

        //- sum_c L_c A_c / sum_c L_c = sum_s l_s p_s p_s / sum_s l_s
        //  (all processors)
        symmTensor meanA_;

        //- Cells holding a segment centre (all processors)
        label nOccupied_;


public:

    // Static Member Functions

        //- The name of field f of the cloud cloudName: the base name for
        //  fiberCloud::defaultName, <base>.<cloudName> otherwise
        static word fieldName(const fieldType f, const word& cloudName);

        //- The base names listed under keyword in dict (absent: none; a
        //  name listed twice counts once). An unknown name is a
        //  FatalIOError naming the keyword and the valid names
        static wordList select(const dictionary& dict);


    // Constructors

        //- Compute the fields of the cloud's current segments on its mesh
        explicit fiberEulerianFields(const fiberCloud& cloud);

        //- No copy construct
        fiberEulerianFields(const fiberEulerianFields&) = delete;

        //- No copy assignment
        void operator=(const fiberEulerianFields&) = delete;


    // Member Functions

        //- fiberA
        const volSymmTensorField& A() const
        {
            return A_;
        }

        //- fiberVolumeFraction
        const volScalarField& volumeFraction() const
        {
            return volumeFraction_;
        }

        //- Sum of the segment lengths per cell [m] (this processor's)
        const scalarField& cellLength() const
        {
            return cellLength_;
        }

        //- Total fiber volume, all processors [m^3]
        scalar fiberVolume() const
        {
            return fiberVolume_;
        }

        //- The fiber-length-weighted domain mean of fiberA (= the
        //  segment-length-weighted A), all processors
        const symmTensor& meanA() const
        {
            return meanA_;
        }

        //- Cells holding a segment centre, all processors
        label nOccupied() const
        {
            return nOccupied_;
        }

        //- Write the fields whose base names are in selected (from select)
        //  into the current time directory
        void write(const wordList& selected) const;

        //- Compute the fields of the cloud, write the selected ones and log
        //  the CPU time taken (fiberCloud's write hook)
        static void write(const fiberCloud& cloud, const wordList& selected);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
