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
        status         | label  | 0 active; 1 in a split family (contact with
                                  its sibling pieces excluded until they
                                  separate); 2 centre beyond an outlet
                                  (parked on the outlet face); 3 centre pushed
                                  beyond a wall (parked on the wall face, the
                                  wall contact pushes it back)
        hingeAngle     | scalar | angle at the segment's start hinge [rad]
                                  (0 for segment 0)
        startHinge     | vector | start hinge x_i [m]: the FiberSet's value,
                                  bit for bit (the persistent data path reads
                                  it at a restart; absent: from the position)
        v, w           | vector | start-hinge and angular velocity of the
                                  last step (friction) [m/s], [1/s]
        vHist, wHist   | vector | Adams-Bashforth 2 history (restart)
        hasHistory     | label  | 1: vHist/wHist valid (restart)
        family         | label  | -1, or the id of the fiber the segment
                                  belonged to before a split (contacts)
        familyIndex    | label  | the segment's index in that fiber
    \endtable
    The fields after diameter are optional on reading (fiberSeed does not
    write them): absent, they take 0, 0, (0 0 0), -1, segmentIndex.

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

        //- Status code (see the table)
        label status_;

        //- 1 when vHist_/wHist_ hold a valid AB2 history
        label hasHistory_;

        //- Pre-split fiber id (-1: none) and index in it
        label family_;
        label familyIndex_;

        //- Unit direction p_i
        vector direction_;

        //- Rates of the last step and the AB2 history
        vector v_;
        vector w_;
        vector vHist_;
        vector wHist_;

        //- Axis length l_i [m]
        scalar length_;

        //- Diameter d [m]
        scalar diameter_;

        //- Angle at the start hinge [rad]
        scalar hingeAngle_;

        //- Start hinge x_i as the FiberSet holds it [m] (NaN: not known,
        //  e.g. seeded; then startHinge() from the position)
        vector hinge_;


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

        //- Fiber id and segment index (the cloud renumbers after a split)
        label& fiberId()
        {
            return fiberId_;
        }

        label& segmentIndex()
        {
            return segmentIndex_;
        }

        label status() const
        {
            return status_;
        }

        label& status()
        {
            return status_;
        }

        label hasHistory() const
        {
            return hasHistory_;
        }

        label& hasHistory()
        {
            return hasHistory_;
        }

        label family() const
        {
            return family_;
        }

        label& family()
        {
            return family_;
        }

        label familyIndex() const
        {
            return familyIndex_;
        }

        label& familyIndex()
        {
            return familyIndex_;
        }

        const vector& v() const
        {
            return v_;
        }

        vector& v()
        {
            return v_;
        }

        const vector& w() const
        {
            return w_;
        }

        vector& w()
        {
            return w_;
        }

        const vector& vHist() const
        {
            return vHist_;
        }

        vector& vHist()
        {
            return vHist_;
        }

        const vector& wHist() const
        {
            return wHist_;
        }

        vector& wHist()
        {
            return wHist_;
        }

        scalar hingeAngle() const
        {
            return hingeAngle_;
        }

        scalar& hingeAngle()
        {
            return hingeAngle_;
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
        //- The exact start hinge (valid: hingeKnown())
        const vector& hinge() const
        {
            return hinge_;
        }

        vector& hinge()
        {
            return hinge_;
        }

        bool hingeKnown() const
        {
            return hinge_.x() == hinge_.x();
        }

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
