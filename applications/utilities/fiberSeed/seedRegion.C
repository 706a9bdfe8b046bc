/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "seedRegion.H"
#include "volMesh.H"
#include "OStringStream.H"
#include "MinMax.H"
#include "periodicShifts.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::seedRegion::regionType>
Foam::seedRegion::regionTypeNames
({
    { regionType::box, "box" },
    { regionType::cylinder, "cylinder" },
    { regionType::cellZone, "cellZone" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seedRegion::seedRegion
(
    const fvMesh& mesh,
    const dictionary& parent,
    regionType type
)
:
    mesh_(mesh),
    type_(type),
    bb_(),
    p1_(Zero),
    axis_(0, 0, 1),
    height_(0),
    radius_(0),
    volume_(0),
    periodic_(false)
{
    const dictionary& dict =
        parent.subDict(regionTypeNames[type_] + "Coeffs");

    switch (type_)
    {
        case regionType::box:
        {
            const point lo(dict.get<point>("min"));
            const point hi(dict.get<point>("max"));
            if (!(hi.x() > lo.x() && hi.y() > lo.y() && hi.z() > lo.z()))
            {
                FatalIOErrorInFunction(dict)
                    << "max " << hi << " must exceed min " << lo
                    << " in every component" << nl << exit(FatalIOError);
            }
            bb_ = boundBox(lo, hi);
            volume_ = bb_.volume();
            if (dict.found("periodic"))
            {
                for (const word& ax : dict.get<wordList>("periodic"))
                {
                    const label i =
                        (ax == "x") ? 0 : (ax == "y") ? 1 : (ax == "z") ? 2 : -1;
                    if (i < 0)
                    {
                        FatalIOErrorInFunction(dict)
                            << "periodic: unknown axis '" << ax
                            << "' (valid: x y z)" << nl << exit(FatalIOError);
                    }
                    periodic_[i] = true;
                }
                checkPeriodic(dict);
            }
            break;
        }
        case regionType::cylinder:
        {
            p1_ = dict.get<point>("p1");
            const point p2(dict.get<point>("p2"));
            radius_ = dict.getCheck<scalar>("radius", scalarMinMax::ge(VSMALL));
            height_ = mag(p2 - p1_);
            if (height_ < VSMALL)
            {
                FatalIOErrorInFunction(dict)
                    << "p1 and p2 coincide" << nl << exit(FatalIOError);
            }
            axis_ = (p2 - p1_)/height_;
            // Bounding box of the two end discs
            vector ext;
            for (direction i = 0; i < 3; ++i)
            {
                ext[i] = radius_*std::sqrt(max(scalar(0), 1 - sqr(axis_[i])));
            }
            bb_ = boundBox(min(p1_, p2) - ext, max(p1_, p2) + ext);
            volume_ = constant::mathematical::pi*sqr(radius_)*height_;
            break;
        }
        case regionType::cellZone:
        {
            zoneName_ = dict.get<word>("name");
            const label zonei = mesh_.cellZones().findZoneID(zoneName_);
            if (zonei < 0)
            {
                FatalIOErrorInFunction(dict)
                    << "No cellZone " << zoneName_ << " in the mesh; its"
                    << " cellZones: " << mesh_.cellZones().names() << nl
                    << exit(FatalIOError);
            }
            const labelList& cells = mesh_.cellZones()[zonei];
            if (cells.empty())
            {
                FatalIOErrorInFunction(dict)
                    << "cellZone " << zoneName_ << " has no cells" << nl
                    << exit(FatalIOError);
            }
            inZone_.setSize(mesh_.nCells(), false);
            bb_ = boundBox::invertedBox;
            for (const label celli : cells)
            {
                inZone_[celli] = true;
                volume_ += mesh_.V()[celli];
                for (const label pointi : mesh_.cellPoints()[celli])
                {
                    bb_.add(mesh_.points()[pointi]);
                }
            }
            break;
        }
    }

    if (type_ != regionType::cellZone)
    {
        checkIntersectsMesh(dict);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::seedRegion::checkPeriodic(const dictionary& dict) const
{
    // The cloud maps a point beyond a cyclic by the pair's separation: the
    // box's period must be that separation
    const List<periodicTransform> T(periodicTransforms(mesh_));
    const vector span(bb_.span());
    for (direction i = 0; i < 3; ++i)
    {
        if (!periodic_[i])
        {
            continue;
        }
        bool found = false;
        for (const periodicTransform& t : T)
        {
            vector e(Zero);
            e[i] = span[i];
            found = found
             || (!t.rotates && mag(mag(t.s) - span[i]) <= 1e-9*span[i]
                 && mag(cmptMag(t.s) - e) <= 1e-9*span[i]);
        }
        if (!found)
        {
            OStringStream shifts;
            for (const periodicTransform& t : T)
            {
                shifts << " " << t;
            }
            FatalIOErrorInFunction(dict)
                << "periodic: axis " << label(i) << " of the box (extent "
                << span[i] << " m) is not a translational cyclic pair of"
                << " the mesh of that separation; the mesh's periodic"
                << " transforms:" << shifts.str().c_str() << nl
                << "Give min and max at the cyclic patches (the mesh's"
                << " bounds are " << mesh_.bounds() << ")." << nl
                << exit(FatalIOError);
        }
    }
}


Foam::point Foam::seedRegion::wrap(const point& x) const
{
    point y(x);
    for (direction i = 0; i < 3; ++i)
    {
        if (periodic_[i])
        {
            const scalar P = bb_.max()[i] - bb_.min()[i];
            y[i] -= P*std::floor((y[i] - bb_.min()[i])/P);
            if (y[i] >= bb_.max()[i])
            {
                y[i] -= P;
            }
        }
    }
    return y;
}


bool Foam::seedRegion::insideCells(const point& xIn) const
{
    const point x(wrap(xIn));
    const label celli = mesh_.findCell(x);
    if (celli < 0)
    {
        return false;
    }
    return type_ != regionType::cellZone || inZone_[celli];
}


bool Foam::seedRegion::inShape(const point& x) const
{
    if (type_ == regionType::cylinder)
    {
        const vector r(x - p1_);
        const scalar h = r & axis_;
        return
            h >= 0 && h <= height_
         && magSqr(r - h*axis_) <= sqr(radius_);
    }
    return bb_.contains(x);
}


bool Foam::seedRegion::sampleInMesh() const
{
    // A lattice over the overlap of the bounding boxes
    const boundBox& meshBb = mesh_.bounds();
    const boundBox common
    (
        max(bb_.min(), meshBb.min()),
        min(bb_.max(), meshBb.max())
    );
    const label n = 16;
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            for (label k = 0; k < n; ++k)
            {
                const vector u(vector(i + 0.5, j + 0.5, k + 0.5)/n);
                const point x(common.min() + cmptMultiply(u, common.span()));
                if (inShape(x) && mesh_.findCell(x) >= 0)
                {
                    return true;
                }
            }
        }
    }

    // The cylinder's axis
    if (type_ == regionType::cylinder)
    {
        const label nAxis = 256;
        for (label k = 0; k < nAxis; ++k)
        {
            const point x(p1_ + ((k + 0.5)/nAxis*height_)*axis_);
            if (mesh_.findCell(x) >= 0)
            {
                return true;
            }
        }
    }

    // A cell centre in the region
    for (const point& x : mesh_.cellCentres())
    {
        if (inShape(x))
        {
            return true;
        }
    }
    return false;
}


void Foam::seedRegion::checkIntersectsMesh(const dictionary& dict) const
{
    const boundBox& meshBb = mesh_.bounds();
    const bool overlap = meshBb.overlaps(bb_);
    if (overlap && sampleInMesh())
    {
        return;
    }

    OStringStream region;
    region << dict.dictName() << " ";
    if (type_ == regionType::box)
    {
        region << "min " << bb_.min() << " max " << bb_.max();
    }
    else
    {
        region
            << "p1 " << p1_ << " p2 " << (p1_ + height_*axis_)
            << " radius " << radius_ << ", bounding box " << bb_.min()
            << " " << bb_.max();
    }
    FatalIOErrorInFunction(dict)
        << "The seeding region (method " << regionTypeNames[type_] << ")"
        << " does not intersect the mesh: " << region.str().c_str()
        << "; the mesh's bounding box is " << meshBb.min() << " "
        << meshBb.max() << "." << nl
        << (
               overlap
             ? "The bounding boxes overlap, but no sample point of the"
               " region lies in a cell of the mesh."
             : "The bounding boxes do not overlap."
           ) << nl
        << "Hint: give " << dict.dictName() << " in the mesh's coordinates"
        << " and units (metres, after blockMesh's scale) so that the"
        << " region lies inside the mesh, or seed a cellZone (method"
        << " cellZone)." << nl
        << "Nothing was written." << nl << exit(FatalIOError);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::seedRegion::sampleCentre
(
    const vector& p,
    const scalar L,
    const scalar a,
    seedRandom& rng,
    point& c
) const
{
    if (type_ == regionType::cylinder)
    {
        const scalar halfAxial = a + 0.5*L*mag(p & axis_);
        const scalar rMax = radius_ - a;
        if (height_ <= 2*halfAxial || rMax <= 0)
        {
            return false;
        }
        // A frame (e1, e2) normal to the axis
        const vector t =
            (mag(axis_.x()) < 0.9) ? vector(1, 0, 0) : vector(0, 1, 0);
        vector e1(t - (t & axis_)*axis_);
        e1 /= mag(e1);
        const vector e2(axis_ ^ e1);

        const scalar h = rng.uniform(halfAxial, height_ - halfAxial);
        const scalar r = rMax*std::sqrt(rng.sample01());
        const scalar phi = constant::mathematical::twoPi*rng.sample01();
        c = p1_ + h*axis_ + r*(std::cos(phi)*e1 + std::sin(phi)*e2);
        return true;
    }

    // box, cellZone: uniform over the (bounding) box shrunk per axis
    const scalar shrinkA = (type_ == regionType::box) ? a : 0;
    for (direction i = 0; i < 3; ++i)
    {
        // (a periodic axis: the whole extent)
        const scalar s = periodic_[i] ? 0 : shrinkA + 0.5*L*mag(p[i]);
        const scalar lo = bb_.min()[i] + s;
        const scalar hi = bb_.max()[i] - s;
        if (hi < lo)
        {
            return false;
        }
        c[i] = rng.uniform(lo, hi);
    }
    return true;
}


bool Foam::seedRegion::contains
(
    const point& c,
    const vector& p,
    const scalar L,
    const scalar a
) const
{
    const point ends[2] = {c - 0.5*L*p, c + 0.5*L*p};

    for (const point& x : ends)
    {
        switch (type_)
        {
            case regionType::box:
            {
                for (direction i = 0; i < 3; ++i)
                {
                    if
                    (
                        !periodic_[i]
                     && (x[i] < bb_.min()[i] + a || x[i] > bb_.max()[i] - a)
                    )
                    {
                        return false;
                    }
                }
                break;
            }
            case regionType::cylinder:
            {
                const vector r(x - p1_);
                const scalar h = r & axis_;
                if
                (
                    h < a || h > height_ - a
                 || magSqr(r - h*axis_) > sqr(radius_ - a)
                )
                {
                    return false;
                }
                break;
            }
            case regionType::cellZone:
            {
                if (!bb_.contains(x))
                {
                    return false;
                }
                break;
            }
        }
    }
    return true;
}


bool Foam::seedRegion::insideMesh
(
    const point& c,
    const vector& p,
    const scalar L,
    const scalar a,
    const label nSeg
) const
{
    const point ends[2] = {c - 0.5*L*p, c + 0.5*L*p};
    for (const point& x : ends)
    {
        if (!insideCells(x))
        {
            return false;
        }
        // The zone has no analytic surface: the points a from each end
        // along +-x, +-y, +-z too (the caps' extremes for a box-shaped zone)
        if (type_ == regionType::cellZone)
        {
            for (direction i = 0; i < 3; ++i)
            {
                vector e(Zero);
                e[i] = a;
                if (!insideCells(x + e) || !insideCells(x - e))
                {
                    return false;
                }
            }
        }
    }
    const scalar l = L/nSeg;
    for (label k = 0; k < nSeg; ++k)
    {
        if (!insideCells(c + ((k + 0.5)*l - 0.5*L)*p))
        {
            return false;
        }
    }
    return true;
}


Foam::string Foam::seedRegion::describe() const
{
    OStringStream os;
    os  << "region: " << regionTypeNames[type_];
    switch (type_)
    {
        case regionType::box:
            os  << " " << bb_.min() << " to " << bb_.max();
            if (anyPeriodic())
            {
                os  << ", periodic in";
                for (direction i = 0; i < 3; ++i)
                {
                    if (periodic_[i])
                    {
                        os  << " " << "xyz"[i];
                    }
                }
            }
            break;
        case regionType::cylinder:
            os  << " from " << p1_ << " to " << (p1_ + height_*axis_)
                << " radius " << radius_;
            break;
        case regionType::cellZone:
            os  << " " << zoneName_ << ", bounding box " << bb_.min()
                << " to " << bb_.max();
            break;
    }
    os  << ", volume " << volume_ << " m^3";
    return os.str();
}


// ************************************************************************* //
