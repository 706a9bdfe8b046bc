/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "contact/WallMesh.H"
#include "contact/WallContact.H"
#include "geometry/ClosestPoints.H"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace
{

using fiberCore::Vector3;

// A foot this far outside a face (barycentric) still lies in it: on a flat
// wall every foot then lies in at least one face despite rounding; a foot
// on a shared edge in two is one contact (the "same region" rule)
constexpr double insideTol = 1e-10;

// Two contacts with normals at less than 30 degrees (and wall points close)
// are the same wall region: the facets of a curved wall. Sharper corners
// (concave, 30 degrees and more between the normals) push from both walls,
// as two planes do: keeping only the nearer one there makes a segment
// pressed into the corner alternate between them every step
constexpr double sameRegionCos = 0.8660254037844386;

bool footInside(const Vector3& q, const Vector3 P[3], const Vector3& n)
{
    const double A2 = n.squaredNorm();
    if (!(A2 > 0.0))
    {
        return false;
    }
    const double u = (P[1] - q).cross(P[2] - q).dot(n)/A2;
    const double v = (P[2] - q).cross(P[0] - q).dot(n)/A2;
    const double w = 1.0 - u - v;
    return u >= -insideTol && v >= -insideTol && w >= -insideTol;
}


// Contact of A with the wall point q (on an edge or at a vertex):
// force F(d/a - 1) along n from the wall to the axis, plus friction, at q.
// Same law as wallPlaneContact (force on A)
fiberCore::PairContact pointContact
(
    const fiberCore::Segment& A,
    const Vector3& vA,
    const Vector3& wA,
    const double sA,
    const Vector3& q,
    const Vector3& n,
    const double d,
    const fiberCore::ContactParameters& par,
    const Vector3& uWall
)
{
    fiberCore::PairContact pc;
    const double h = d/A.a - 1.0;
    if (!(h < par.ev.hCut))
    {
        return pc;
    }
    pc.active = true;
    pc.sA = sA;
    pc.n = n;
    pc.point = q;
    pc.fN = par.ev.force(h);
    pc.force = pc.fN*n;
    const Vector3 dv = vA + wA.cross(q - A.x0) - uWall;
    pc.kN = par.implicit
      ? par.ev.responseStiffness
        (
            h, std::max(-dv.dot(n), 0.0)*par.dt/A.a, A.a
        )
      : par.ev.stiffness(h, A.a);
    if (par.implicit)
    {
        // (the normal to an edge or vertex turns with the move, as for a
        // pair: PairContact::kT)
        pc.kT = pc.fN/std::max(d, A.a);
    }
    if (par.hasFriction())
    {
        if (par.implicit)
        {
            pc.cT = par.frictionCoefficient(pc.fN, n, dv);
        }
        else
        {
            Vector3 f;
            if (par.frictionForce(pc.fN, n, dv, f))
            {
                pc.force -= f;
            }
        }
    }
    return pc;
}

} // End anonymous namespace


fiberCore::WallMesh::WallMesh
(
    const std::vector<Vector3>& points,
    const std::vector<std::array<int, 3>>& triangles,
    double cellSize
)
{
    if (!(cellSize > 0.0) || !std::isfinite(cellSize))
    {
        throw std::invalid_argument
        (
            "WallMesh: cell size " + std::to_string(cellSize) + " is not > 0"
        );
    }
    const int nPoints = int(points.size());
    points_ = points;
    tri_.resize(triangles.size());
    std::map<std::pair<int, int>, int> edgeId;
    std::vector<std::vector<int>> eTris;
    std::vector<std::vector<int>> vTris(nPoints);
    Vector3 lo = Vector3::Constant(HUGE_VAL);
    Vector3 hi = -lo;
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
        Tri& T = tri_[t];
        for (int k = 0; k < 3; ++k)
        {
            const int i = triangles[t][k];
            if (i < 0 || i >= nPoints)
            {
                throw std::invalid_argument
                (
                    "WallMesh: triangle " + std::to_string(t)
                  + " has vertex index " + std::to_string(i)
                  + " outside [0, " + std::to_string(nPoints) + ")"
                );
            }
            T.vertex[k] = i;
            T.P[k] = points[i];
            vTris[i].push_back(int(t));
        }
        T.n = (T.P[1] - T.P[0]).cross(T.P[2] - T.P[0]);
        const double An = T.n.norm();
        T.n = An > 0.0 ? Vector3(T.n/An) : Vector3::Zero();
        T.lo = T.P[0].cwiseMin(T.P[1]).cwiseMin(T.P[2]);
        T.hi = T.P[0].cwiseMax(T.P[1]).cwiseMax(T.P[2]);
        lo = lo.cwiseMin(T.lo);
        hi = hi.cwiseMax(T.hi);
        for (int k = 0; k < 3; ++k)
        {
            const int i0 = T.vertex[k];
            const int i1 = T.vertex[(k + 1)%3];
            const auto key = std::make_pair(std::min(i0, i1), std::max(i0, i1));
            auto it = edgeId.find(key);
            if (it == edgeId.end())
            {
                it = edgeId.emplace(key, int(eTris.size())).first;
                eTris.emplace_back();
                edgeVertex_.push_back({key.first, key.second});
            }
            T.edge[k] = it->second;
            eTris[it->second].push_back(int(t));
        }
    }

    // Adjacency (CSR) and the mean face normals of edges and vertices (the
    // push direction when an axis lies on or behind the feature)
    auto csr = [this]
    (
        const std::vector<std::vector<int>>& lists,
        std::vector<int>& start,
        std::vector<int>& items,
        std::vector<Vector3>& normal
    )
    {
        start.assign(1, 0);
        items.clear();
        normal.clear();
        for (const std::vector<int>& l : lists)
        {
            Vector3 s = Vector3::Zero();
            for (const int t : l)
            {
                items.push_back(t);
                s += tri_[t].n;
            }
            start.push_back(int(items.size()));
            const double ns = s.norm();
            normal.push_back
            (
                ns > 0.0 ? Vector3(s/ns) : (l.empty() ? s : tri_[l[0]].n)
            );
        }
    };
    csr(eTris, edgeStart_, edgeTris_, edgeNormal_);
    csr(vTris, vertexStart_, vertexTris_, vertexNormal_);

    // Uniform grid over the walls' bounding box, capped in size by growing
    // the cells (a coarser grid is still correct, only slower)
    if (tri_.empty())
    {
        lo = hi = Vector3::Zero();
    }
    const Vector3 span = hi - lo;
    const double maxCells = std::max(4096.0, 8.0*double(tri_.size()));
    double h = cellSize;
    for (;;)
    {
        double total = 1.0;
        for (int c = 0; c < 3; ++c)
        {
            nCell_[c] = std::max(1, int(std::min(span[c]/h, 1e6)));
            total *= nCell_[c];
        }
        if (total <= maxCells)
        {
            break;
        }
        h *= 1.25;
    }
    origin_ = lo;
    for (int c = 0; c < 3; ++c)
    {
        cell_[c] = span[c] > 0.0 ? span[c]/nCell_[c] : 1.0;
    }
    const int nc = nCell_[0]*nCell_[1]*nCell_[2];
    std::vector<std::vector<int>> bins(nc);
    auto index = [this](const Vector3& x, int c)
    {
        const double f = std::floor((x[c] - origin_[c])/cell_[c]);
        return int(std::max(0.0, std::min(f, double(nCell_[c] - 1))));
    };
    for (std::size_t t = 0; t < tri_.size(); ++t)
    {
        const Tri& T = tri_[t];
        for (int i = index(T.lo, 0); i <= index(T.hi, 0); ++i)
        for (int j = index(T.lo, 1); j <= index(T.hi, 1); ++j)
        for (int k = index(T.lo, 2); k <= index(T.hi, 2); ++k)
        {
            bins[(k*nCell_[1] + j)*nCell_[0] + i].push_back(int(t));
        }
    }
    cellStart_.assign(1, 0);
    for (const std::vector<int>& b : bins)
    {
        cellTris_.insert(cellTris_.end(), b.begin(), b.end());
        cellStart_.push_back(int(cellTris_.size()));
    }
    stamp_.assign(tri_.size(), 0);
    slot_.assign(tri_.size(), -1);
}


int fiberCore::WallMesh::nOpenEdges() const
{
    int n = 0;
    for (int e = 0; e < nEdges(); ++e)
    {
        n += edgeStart_[e + 1] - edgeStart_[e] == 1;
    }
    return n;
}


void fiberCore::WallMesh::findTriangles
(
    const Vector3& lo,
    const Vector3& hi,
    std::vector<int>& out
)
{
    out.clear();
    if (tri_.empty())
    {
        return;
    }
    if (++query_ == 0)
    {
        std::fill(stamp_.begin(), stamp_.end(), 0u);
        query_ = 1;
    }
    int i0[3], i1[3];
    for (int c = 0; c < 3; ++c)
    {
        const double f0 = std::floor((lo[c] - origin_[c])/cell_[c]);
        const double f1 = std::floor((hi[c] - origin_[c])/cell_[c]);
        if (!(f1 >= 0.0) || !(f0 <= nCell_[c] - 1.0))
        {
            return;     // the box misses the walls' bounding box (or NaN)
        }
        i0[c] = int(std::max(0.0, f0));
        i1[c] = int(std::min(f1, nCell_[c] - 1.0));
    }
    for (int k = i0[2]; k <= i1[2]; ++k)
    for (int j = i0[1]; j <= i1[1]; ++j)
    for (int i = i0[0]; i <= i1[0]; ++i)
    {
        const int c = (k*nCell_[1] + j)*nCell_[0] + i;
        for (int m = cellStart_[c]; m < cellStart_[c + 1]; ++m)
        {
            const int t = cellTris_[m];
            if (stamp_[t] == query_)
            {
                continue;
            }
            stamp_[t] = query_;
            const Tri& T = tri_[t];
            if ((T.lo.array() > hi.array()).any() || (T.hi.array() < lo.array()).any())
            {
                slot_[t] = -1;
                continue;
            }
            out.push_back(t);
        }
    }
}


bool fiberCore::WallMesh::sameRegion
(
    const Contact& c,
    const Contact& k,
    const double join2,
    const double range
) const
{
    // Wall points close: one touching region (facets of a curved wall)
    if ((c.pc.point - k.pc.point).squaredNorm() < join2)
    {
        return true;
    }
    // Faces of one plane, or pieces of one straight edge: one support,
    // however far apart the feet (a segment lying on it)
    const double tol = 1e-9*range;
    if (c.kind == Kind::plane && k.kind == Kind::plane)
    {
        const Vector3& n = tri_[c.id].n;
        const Vector3& m = tri_[k.id].n;
        return n.dot(m) > 1.0 - 1e-12
            && std::abs((tri_[c.id].P[0] - tri_[k.id].P[0]).dot(n)) < tol;
    }
    if (c.kind == Kind::edge && k.kind == Kind::edge)
    {
        const Vector3& p0 = points_[edgeVertex_[c.id][0]];
        const Vector3 d = (points_[edgeVertex_[c.id][1]] - p0).normalized();
        const Vector3& q0 = points_[edgeVertex_[k.id][0]];
        const Vector3 e = (points_[edgeVertex_[k.id][1]] - q0).normalized();
        return d.cross(e).norm() < 1e-12 && (q0 - p0).cross(d).norm() < tol;
    }
    return false;
}


bool fiberCore::WallMesh::localMinimum(const Eval& e) const
{
    const std::vector<int>* start = nullptr;
    const std::vector<int>* items = nullptr;
    if (e.c.kind == Kind::edge)
    {
        start = &edgeStart_;
        items = &edgeTris_;
    }
    else if (e.c.kind == Kind::vertex)
    {
        start = &vertexStart_;
        items = &vertexTris_;
    }
    else
    {
        return true;
    }
    for (int m = (*start)[e.c.id]; m < (*start)[e.c.id + 1]; ++m)
    {
        const int t = (*items)[m];
        // Every triangle of the feature overlaps the query box (the
        // feature is within the cut-off), so it was evaluated
        if (stamp_[t] != query_ || slot_[t] < 0)
        {
            return false;
        }
        const Contact& o = eval_[slot_[t]].c;
        if (o.kind != e.c.kind || o.id != e.c.id)
        {
            return false;
        }
    }
    return true;
}


int fiberCore::WallMesh::segmentContacts
(
    const Segment& A,
    const Vector3& v,
    const Vector3& w,
    const ContactParameters& par,
    std::vector<Contact>& out
)
{
    out.clear();
    const double range = par.ev.cutoffDistance(A.a, 0.0, A.a);
    const Vector3 lo = A.x0.cwiseMin(A.end()).array() - range;
    const Vector3 hi = A.x0.cwiseMax(A.end()).array() + range;
    findTriangles(lo, hi, cand_);
    if (cand_.empty())
    {
        return 0;
    }

    // Each candidate triangle's own closest feature and distance
    eval_.resize(cand_.size());
    for (std::size_t i = 0; i < cand_.size(); ++i)
    {
        const int t = cand_[i];
        const Tri& T = tri_[t];
        slot_[t] = int(i);
        Eval& e = eval_[i];
        e.tri = t;
        const ClosestPoints cp = closestPointToPlane(A, T.P[0], T.n);
        const Vector3 x = A.at(cp.sA);
        const Vector3 foot = x + cp.G;
        bool plane =
            footInside(foot, T.P, (T.P[1] - T.P[0]).cross(T.P[2] - T.P[0]));
        SegmentTriangleClosest st;
        if (!plane)
        {
            st = closestPointsSegmentTriangle(A, T.P[0], T.P[1], T.P[2]);
            // The axis through the face: its end behind the plane (d <= 0)
            // gets the plane's full-contact push, as wallPlanes gives
            plane = st.feature == TriangleFeature::face;
        }
        const double hP = (x - T.P[0]).dot(T.n);
        if (plane)
        {
            e.c.kind = Kind::plane;
            e.c.rank = 0;
            e.c.id = t;
            e.c.d = std::max(hP, 0.0);
            e.c.pc.sA = cp.sA;
            e.c.pc.point = foot;
            e.c.pc.n = T.n;
        }
        else if
        (
            std::abs((A.end() - A.x0).dot(T.n)) <= 1e-12*A.l
         && st.G.norm() <= std::abs(hP) + 1e-9*A.a
        )
        {
            // An axis parallel to the face (closestPointToPlane's test) and
            // passing over its boundary, as near as the plane: a face
            // contact at the boundary point under the axis (continuous
            // with the foot contact as the foot leaves the face), not an
            // edge one, which both triangles of the edge would report
            e.c.kind = Kind::plane;
            e.c.rank = 1;
            e.c.id = t;
            e.c.d = std::max(hP, 0.0);
            e.c.pc.sA = st.sA;
            e.c.pc.point = st.q;
            e.c.pc.n = T.n;
        }
        else
        {
            const Vector3 xs = A.at(st.sA);
            Vector3 nRef;
            if (st.feature == TriangleFeature::edge)
            {
                e.c.kind = Kind::edge;
                e.c.rank = 2;
                e.c.id = T.edge[st.index];
                nRef = edgeNormal_[e.c.id];
            }
            else
            {
                e.c.kind = Kind::vertex;
                e.c.rank = 3;
                e.c.id = T.vertex[st.index];
                nRef = vertexNormal_[e.c.id];
            }
            const Vector3 u = xs - st.q;
            const double du = u.norm();
            if (du > 1e-12*A.a && u.dot(nRef) > 0.0)
            {
                e.c.d = du;
                e.c.pc.n = u/du;
            }
            else
            {
                // On or behind the feature: the full-contact push along
                // the feature's mean normal
                e.c.d = 0.0;
                e.c.pc.n = nRef;
            }
            e.c.pc.sA = st.sA;
            e.c.pc.point = st.q;
        }
        e.active = e.c.d/A.a - 1.0 < par.ev.hCut;
    }

    // Local minima, nearest first, one per wall region: of contacts of one
    // region at the same distance (to 1e-9 a) the better rank is kept
    // (a foot inside a face before a face boundary, an edge, a vertex)
    order_.clear();
    for (std::size_t i = 0; i < eval_.size(); ++i)
    {
        if (eval_[i].active && localMinimum(eval_[i]))
        {
            order_.push_back(int(i));
        }
    }
    std::sort
    (
        order_.begin(), order_.end(),
        [this](int i, int j)
        {
            const Contact& a = eval_[i].c;
            const Contact& b = eval_[j].c;
            if (a.d != b.d) return a.d < b.d;
            if (a.rank != b.rank) return a.rank < b.rank;
            return a.id < b.id;
        }
    );
    const double join2 = 4.0*range*range;
    kept_.clear();
    for (const int i : order_)
    {
        const Contact& c = eval_[i].c;
        bool same = false;
        for (int& k : kept_)
        {
            const Contact& o = eval_[k].c;
            if (c.pc.n.dot(o.pc.n) > sameRegionCos && sameRegion(c, o, join2, range))
            {
                same = true;
                if (c.rank < o.rank && c.d <= o.d + 1e-9*A.a)
                {
                    k = i;
                }
                break;
            }
        }
        if (!same)
        {
            kept_.push_back(i);
        }
    }

    for (const int i : kept_)
    {
        Contact c = eval_[i].c;
        c.u = velocity_.empty() ? Vector3::Zero() : velocity_[eval_[i].tri];
        if (c.rank == 0)
        {
            // Exactly the wallPlanes law on this face's plane
            const Tri& T = tri_[eval_[i].tri];
            c.pc = wallPlaneContact(A, v, w, WallPlane{T.P[0], T.n, c.u}, par);
        }
        else
        {
            c.pc = pointContact
            (
                A, v, w, c.pc.sA, c.pc.point, c.pc.n, c.d, par, c.u
            );
        }
        if (c.pc.active)
        {
            out.push_back(c);
        }
    }
    return int(out.size());
}


void fiberCore::WallMesh::setVelocities(const std::vector<Vector3>& u)
{
    if (!u.empty() && u.size() != tri_.size())
    {
        throw std::invalid_argument("WallMesh::setVelocities: one velocity"
            " per triangle");
    }
    velocity_ = u;
}


int fiberCore::WallMesh::addLoads
(
    const std::vector<Segment>& segments,
    const std::vector<Vector3>& v,
    const std::vector<Vector3>& w,
    const ContactParameters& par,
    SegmentLoads& loads
)
{
    const bool moving = !v.empty() && !w.empty();
    const Vector3 zero = Vector3::Zero();
    std::vector<Contact> contacts;
    int nActive = 0;
    for (std::size_t k = 0; k < segments.size(); ++k)
    {
        const Segment& A = segments[k];
        nActive += segmentContacts
        (
            A, moving ? v[k] : zero, moving ? w[k] : zero, par, contacts
        );
        for (const Contact& c : contacts)
        {
            loads.add(k, c.pc.point - A.x0, c.pc.force);
            if (par.implicit)
            {
                // Backward Euler against the wall's motion (factor 1)
                loads.addResponse(k, c.pc.point - A.x0,
                    contactResponse(c.pc, par.dt, 1.0), c.u);
            }
        }
    }
    return nActive;
}
