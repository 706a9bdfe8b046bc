/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberSegment

Description
    The fiberFoam particle: one rigid segment of a fiber (MODEL.md "Fibers").
    The particle position (the Lagrangian "positions") is the segment centre
    c_i = x_i + (l_i/2) p_i; the segment is rebuilt from it with its unit
    direction p_i and axis length l_i. Fibers are chains of these particles
    sharing a fiberId, ordered by segmentIndex (0 = the segment that starts
    at the fiber's first free end).

    Lagrangian fields written per segment:
    \table
        Field          | Type   | Meaning
        fiberId        | label  | fiber the segment belongs to
        segmentIndex   | label  | position in the chain, 0..N-1
        direction      | vector | unit direction p_i
        length         | scalar | axis length l_i [m]
        diameter       | scalar | diameter d [m]
    \endtable

SourceFiles
    fiberSegment.C
    fiberSegmentIO.C

\*---------------------------------------------------------------------------*/

#ifndef fiberSegment_H
#define fiberSegment_H

#include "particle.H"
#include "IOstream.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberSegment;

Ostream& operator<<(Ostream&, const fiberSegment&);


/*---------------------------------------------------------------------------*\
                        Class fiberSegment Declaration
\*---------------------------------------------------------------------------*/

class fiberSegment
:
    public particle
{
    // Private data (labels first: the binary block has no padding)

        //- Fiber this segment belongs to
        label fiberId_;

        //- Index of the segment along its fiber
        label segmentIndex_;

        //- Unit direction p_i
        vector direction_;

        //- Axis length l_i [m]
        scalar length_;

        //- Diameter d [m]
        scalar diameter_;


public:

    friend class Cloud<fiberSegment>;

    //- Runtime type information
    TypeName("fiberSegment");

    //- Size in bytes of the fields (the binary block after particle's)
    static const std::size_t sizeofFields;


    // Constructors

        //- Construct at a centre position, locating the cell if celli < 0
        fiberSegment
        (
            const polyMesh& mesh,
            const vector& centre,
            const label celli,
            const label fiberId,
            const label segmentIndex,
            const vector& direction,
            const scalar length,
            const scalar diameter
        );

        //- Construct from Istream
        fiberSegment
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        //- Construct and return a clone
        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new fiberSegment(*this));
        }

        //- Factory for reading a cloud
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh)
            :
                mesh_(mesh)
            {}

            autoPtr<fiberSegment> operator()(Istream& is) const
            {
                return autoPtr<fiberSegment>::New(mesh_, is, true);
            }
        };


    // Member Functions

        label fiberId() const
        {
            return fiberId_;
        }

        label segmentIndex() const
        {
            return segmentIndex_;
        }

        const vector& direction() const
        {
            return direction_;
        }

        //- Unit direction p_i (the cloud sets it after a step)
        vector& direction()
        {
            return direction_;
        }

        scalar length() const
        {
            return length_;
        }

        scalar diameter() const
        {
            return diameter_;
        }

        //- Start hinge x_i = c_i - (l_i/2) p_i
        vector startHinge() const
        {
            return position() - 0.5*length_*direction_;
        }

        //- End hinge x_{i+1} = c_i + (l_i/2) p_i
        vector endHinge() const
        {
            return position() + 0.5*length_*direction_;
        }


    // Transformations (cyclic and processor patches)

        //- Rotate the direction with the patch transform
        virtual void transformProperties(const tensor& T);

        //- A separation leaves the direction unchanged
        virtual void transformProperties(const vector& separation);


    // I-O

        //- Read the fields of all segments of a cloud
        static void readFields(Cloud<fiberSegment>& c);

        //- Write the fields of all segments of a cloud
        static void writeFields(const Cloud<fiberSegment>& c);

        friend Ostream& operator<<(Ostream&, const fiberSegment&);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
