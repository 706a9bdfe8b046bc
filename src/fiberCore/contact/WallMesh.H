/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    fiberCore::WallMesh

Description
    Contact of capsules with a triangulated wall of any shape (docs/model.md
    "Walls"; docs/core-contact.md section 8): curved, non-convex,
    with edges and corners. The same law as WallPlane: excluded-volume force
    F(h), h = d/a - 1 with d the axis-wall distance (0 when the axis is at
    or behind the wall: the finite full-contact push), explicit regularised
    Coulomb friction with the wall at rest, acting at the wall point.

    Built once: triangles (vertex triples, (P1 - P0) x (P2 - P0) pointing
    into the fluid), their edge and vertex adjacency, and a uniform grid of
    cells (edge cellSize, at most max(4096, 8 n_triangles) cells) holding
    each triangle in every cell its bounding box overlaps. Per segment the
    cells of its axis box grown by the cut-off are visited: O(1) per segment.

    Per segment and candidate triangle T (normal n_T):
    1. Face: the wall-plane contact with T's plane (closestPointToPlane: the
       nearer end, the middle if parallel). If its foot lies in T (closed,
       barycentric >= -1e-10) the contact is wallPlaneContact itself, so a
       flat wall gives exactly the wallPlanes load.
       The same if the axis passes through T (d = 0, the full push).
    2. Otherwise the segment-triangle closest points
       (closestPointsSegmentTriangle): a point q on an edge or at a vertex
       of T, normal (x - q)/|x - q| (the feature's mean face normal when
       the axis is on or behind it). For an axis parallel to T (ends at
       equal height to 1e-12 l) passing over T's boundary (q as near as
       the plane, to 1e-9 a) it is a face contact of T at q instead.
    Rules that keep one contact per touching wall region:
    - Local minimum: an edge (vertex) point counts only if EVERY triangle
      sharing that edge (vertex) has it as its own closest point. If one of
      them reaches closer (its interior or another edge), the point is not
      a local minimum of the distance to the wall, and that triangle's own
      contact is the one. Shared features count once. Between coplanar
      triangles this leaves exactly the face that holds the foot; at a
      convex edge (a step) the face contact passes continuously to one
      edge contact.
    - Same region: sorted by distance, a contact is dropped (or, at the
      same distance to 1e-9 a and of a better rank, replaces it) if a
      nearer kept one has a normal at less than 30 degrees
      (n.n' > cos 30) and either a wall point within 2 (1 + hCut) a, or the
      same plane (coplanar faces), or the same straight line (collinear
      edge pieces). This joins the facets of a curved wall (facet angles
      below 30 degrees) into one contact, so that no force jumps when a
      capsule crosses a shallow facet edge, keeps one contact for a
      segment lying on a flat wall or along a straight edge however
      finely they are split, while the two walls of a concave corner
      (30 degrees or more between the normals) each push, as planes do.

Usage
    WallMesh walls(points, triangles, cellSize);
    int nActive = walls.addLoads(segments, v, w, par, loads);

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_WallMesh_H
#define fiberCore_WallMesh_H

#include "contact/PairContact.H"
#include "geometry/SegmentTriangle.H"

#include <array>
#include <vector>

namespace fiberCore
{

class WallMesh
{
public:

    //- Which wall feature a contact is on
    enum class Kind
    {
        plane,      //- the face's plane (foot inside, or axis through it)
        edge,
        vertex
    };

    //- One contact of a segment with the wall
    struct Contact
    {
        PairContact pc;
        Kind kind = Kind::plane;

        //- 0: foot in the face (or axis through it), 1: axis parallel
        //  over the face's boundary, 2: edge, 3: vertex
        int rank = 0;

        //- Triangle, or edge, or vertex id
        int id = -1;

        //- Axis-wall distance (clamped at 0) [m]
        double d = 0.0;

        //- Velocity of the wall there [m/s] (its triangle's)
        Vector3 u = Vector3::Zero();
    };


    //- Construct from the points, the triangles (indices into points, the
    //  normal (P1 - P0) x (P2 - P0) into the fluid) and the grid cell edge
    //  (> 0; e.g. the largest segment length plus twice the cut-off).
    //  Throws std::invalid_argument on bad indices or a bad cell size.
    WallMesh
    (
        const std::vector<Vector3>& points,
        const std::vector<std::array<int, 3>>& triangles,
        double cellSize
    );

    int nTriangles() const
    {
        return int(tri_.size());
    }

    int nEdges() const
    {
        return int(edgeStart_.size()) - 1;
    }

    //- Edges with one triangle only (a wall's free rim)
    int nOpenEdges() const;

    //- Grid cells per direction
    const std::array<int, 3>& nCells() const
    {
        return nCell_;
    }

    //- The contacts of one segment (cleared first); v, w its start-hinge
    //  and angular velocities (zero: no friction). Returns their number.
    int segmentContacts
    (
        const Segment& A,
        const Vector3& v,
        const Vector3& w,
        const ContactParameters& par,
        std::vector<Contact>& out
    );

    //- Wall velocity per triangle [m/s] (a moving wall: friction and the
    //  implicit response are relative to it); empty or size nTriangles()
    //  (std::invalid_argument otherwise); default: at rest
    void setVelocities(const std::vector<Vector3>& u);

    //- Add the wall contact forces of all segments to loads (v, w as in
    //  addContactLoads; empty: at rest). Returns the number of contacts.
    int addLoads
    (
        const std::vector<Segment>& segments,
        const std::vector<Vector3>& v,
        const std::vector<Vector3>& w,
        const ContactParameters& par,
        SegmentLoads& loads
    );

    //- Triangles whose bounding box may overlap [lo, hi] (each once)
    void findTriangles
    (
        const Vector3& lo,
        const Vector3& hi,
        std::vector<int>& out
    );


private:

    struct Tri
    {
        Vector3 P[3];
        Vector3 n;
        Vector3 lo, hi;
        std::array<int, 3> vertex;
        //- Global edge of local edge k (P_k P_k+1)
        std::array<int, 3> edge;
    };

    //- Per-candidate result of one query
    struct Eval
    {
        int tri;
        Contact c;
        bool active;
    };

    std::vector<Vector3> points_;
    std::vector<Tri> tri_;

    //- Velocity per triangle (empty: at rest)
    std::vector<Vector3> velocity_;

    //- The two points of each edge
    std::vector<std::array<int, 2>> edgeVertex_;

    //- Triangles of each edge and of each vertex (CSR)
    std::vector<int> edgeStart_, edgeTris_;
    std::vector<int> vertexStart_, vertexTris_;

    //- Mean unit face normal of each edge and vertex
    std::vector<Vector3> edgeNormal_, vertexNormal_;

    //- Grid
    Vector3 origin_;
    Vector3 cell_;
    std::array<int, 3> nCell_;
    std::vector<int> cellStart_, cellTris_;

    //- Query workspace: stamp and candidate slot per triangle
    std::vector<unsigned> stamp_;
    std::vector<int> slot_;
    unsigned query_ = 0;
    std::vector<int> cand_;
    std::vector<Eval> eval_;
    std::vector<int> order_;
    std::vector<int> kept_;

    //- Is the feature of eval e a local minimum (all triangles sharing it
    //  see it as their closest point)?
    bool localMinimum(const Eval& e) const;

    //- Are the contacts c and k (normals at less than 90 degrees) one wall
    //  region: wall points within sqrt(join2), or feet on one plane, or
    //  points on one straight edge line?
    bool sameRegion
    (
        const Contact& c,
        const Contact& k,
        double join2,
        double range
    ) const;
};

} // End namespace fiberCore

#endif
