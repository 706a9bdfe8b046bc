/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Unit tests of the triangulated-wall contact (contact/WallMesh): a flat
    wall and the inside of a box give exactly the wallPlanes loads; a
    convex step edge and a facetted (curved) cylinder give one contact of
    continuous magnitude, the nearest (no double count, no gap); the grid
    never misses a triangle within the cut-off.

    Rounding: coordinates O(1e-4) m, a = 1e-5 m. The plane of a face and
    the wallPlanes plane differ only in the point taken on it, so the
    heights d differ by rounding, ~1e-16 x 1e-4 m = 1e-20 m, i.e. 1e-15 in
    h = d/a - 1; F changes by B_ev 1e-15 = 1e-14 relative and friction
    likewise. Tolerance 1e-10 of the force scale: 1e4 above that.

\*---------------------------------------------------------------------------*/

#include "contact/WallMesh.H"
#include "contact/WallContact.H"
#include "geometry/SegmentTriangle.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace fiberCore;

namespace
{

constexpr double a = 1e-5;
constexpr double l = 1e-4;

ContactParameters parameters(double mu)
{
    ContactParameters par = ContactParameters::defaults(10.0, 10.0, l);
    par.mu = mu;
    return par;
}

struct Surface
{
    std::vector<Vector3> points;
    std::vector<std::array<int, 3>> tris;

    //- A rectangle corner + u*i/nu + v*j/nv, split into triangles with
    //  alternating diagonals; normal along u x v
    void rectangle(const Vector3& c, const Vector3& u, const Vector3& v, int nu, int nv)
    {
        const int base = int(points.size());
        for (int j = 0; j <= nv; ++j)
        {
            for (int i = 0; i <= nu; ++i)
            {
                points.push_back(c + (double(i)/nu)*u + (double(j)/nv)*v);
            }
        }
        auto id = [&](int i, int j) { return base + j*(nu + 1) + i; };
        for (int j = 0; j < nv; ++j)
        {
            for (int i = 0; i < nu; ++i)
            {
                if ((i + j)%2 == 0)
                {
                    tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
                    tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
                }
                else
                {
                    tris.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
                    tris.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
                }
            }
        }
    }

    //- Merge coincident points (the walls of a box share their edges)
    void merge()
    {
        std::vector<int> map(points.size());
        std::vector<Vector3> kept;
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            map[i] = -1;
            for (std::size_t k = 0; k < kept.size(); ++k)
            {
                if ((kept[k] - points[i]).norm() < 1e-12*l)
                {
                    map[i] = int(k);
                    break;
                }
            }
            if (map[i] < 0)
            {
                map[i] = int(kept.size());
                kept.push_back(points[i]);
            }
        }
        for (auto& t : tris)
        {
            for (int& i : t)
            {
                i = map[i];
            }
        }
        points = kept;
    }
};

Vector3 randomUnit(std::mt19937& rng)
{
    std::normal_distribution<double> N(0.0, 1.0);
    return Vector3(N(rng), N(rng), N(rng)).normalized();
}

std::string describe(const std::vector<WallMesh::Contact>& out, double scale)
{
    std::ostringstream os;
    for (const WallMesh::Contact& c : out)
    {
        os  << "\n    rank " << c.rank << " id " << c.id << " d/a " << c.d/scale
            << " n (" << c.pc.n.transpose() << ") point/a ("
            << c.pc.point.transpose()/scale << ")";
    }
    return os.str();
}

void expectSameLoads(const SegmentLoads& x, const SegmentLoads& y, double scale, int trial)
{
    ASSERT_EQ(x.force.size(), y.force.size());
    for (std::size_t k = 0; k < x.force.size(); ++k)
    {
        ASSERT_NEAR((x.force[k] - y.force[k]).norm(), 0.0, 1e-10*scale)
            << "trial " << trial << " segment " << k;
        ASSERT_NEAR((x.torque[k] - y.torque[k]).norm(), 0.0, 1e-10*scale*l)
            << "trial " << trial << " segment " << k;
    }
}

} // End anonymous namespace


TEST(wallMesh, flatWallEqualsWallPlane)
{
    // The wall z = 0 over [-5l, 5l]^2 as 20 x 20 squares (triangle edges
    // 0.5 l, smaller than a segment); segments of random direction (a
    // quarter of them parallel to the wall) at heights -0.5 a ... 1.8 a,
    // random velocities, friction on: force and moment identical to the
    // wallPlanes plane
    Surface s;
    s.rectangle(Vector3(-5*l, -5*l, 0), Vector3(10*l, 0, 0), Vector3(0, 10*l, 0), 20, 20);
    WallMesh walls(s.points, s.tris, 1.5*l);
    const WallPlane plane{Vector3(0.3*l, -0.2*l, 0), Vector3(0, 0, 1)};
    const ContactParameters par = parameters(0.3);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    int nContacts = 0;
    for (int trial = 0; trial < 400; ++trial)
    {
        std::vector<Segment> segs;
        std::vector<Vector3> v, w;
        for (int k = 0; k < 10; ++k)
        {
            Vector3 p = randomUnit(rng);
            if (k%4 == 0)
            {
                p = Vector3(p.x(), p.y(), 0).normalized();
            }
            const double z = (0.65 + 1.15*U(rng))*a;
            const Segment A{Vector3(3*l*U(rng), 3*l*U(rng), 0), p, l, a};
            // The lower end (or the axis) at height z
            const double zLow = std::min(0.0, l*p.z());
            segs.push_back(Segment{A.x0 + Vector3(0, 0, z - zLow), p, l, a});
            v.push_back(10*par.epsV*Vector3(U(rng), U(rng), U(rng)));
            w.push_back(10*par.epsV/l*Vector3(U(rng), U(rng), U(rng)));
        }
        SegmentLoads mesh, planes;
        mesh.reset(segs.size());
        planes.reset(segs.size());
        const int nm = walls.addLoads(segs, v, w, par, mesh);
        const int np = addWallLoads(segs, v, w, {plane}, {}, par, planes);
        ASSERT_EQ(nm, np) << "trial " << trial;
        nContacts += nm;
        expectSameLoads(mesh, planes, par.ev.force(-1.0), trial);
    }
    EXPECT_GT(nContacts, 1000);
}


TEST(wallMesh, boxInsideEqualsWallPlanes)
{
    // The inside of the box [0, 4l]^3, each wall 3 x 3 squares, normals
    // inward; segments near the corners and edges: two or three walls push
    // each, exactly as the six wallPlanes planes
    const double L = 4*l;
    Surface s;
    s.rectangle(Vector3(0, 0, 0), Vector3(L, 0, 0), Vector3(0, L, 0), 3, 3);   // z = 0
    s.rectangle(Vector3(0, 0, L), Vector3(0, L, 0), Vector3(L, 0, 0), 3, 3);   // z = L
    s.rectangle(Vector3(0, 0, 0), Vector3(0, 0, L), Vector3(L, 0, 0), 3, 3);   // y = 0
    s.rectangle(Vector3(0, L, 0), Vector3(L, 0, 0), Vector3(0, 0, L), 3, 3);   // y = L
    s.rectangle(Vector3(0, 0, 0), Vector3(0, L, 0), Vector3(0, 0, L), 3, 3);   // x = 0
    s.rectangle(Vector3(L, 0, 0), Vector3(0, 0, L), Vector3(0, L, 0), 3, 3);   // x = L
    s.merge();
    WallMesh walls(s.points, s.tris, 1.5*l);
    EXPECT_EQ(walls.nOpenEdges(), 0);
    std::vector<WallPlane> planes;
    for (int c = 0; c < 3; ++c)
    {
        Vector3 n = Vector3::Zero();
        n[c] = 1;
        planes.push_back({Vector3::Zero(), n});
        planes.push_back({L*Vector3::Ones(), -n});
    }
    const ContactParameters par = parameters(0.2);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    int nMulti = 0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        // A short segment (l/4) with its ends 0.5 a ... 2 a from a corner
        const Vector3 corner(L*(rng()%2), L*(rng()%2), L*(rng()%2));
        const Vector3 inward = (0.5*L*Vector3::Ones() - corner).cwiseSign();
        const Vector3 off = (0.5 + 1.5*Vector3(U(rng), U(rng), U(rng)).array()).matrix()*a;
        const Vector3 x0 = corner + inward.cwiseProduct(off);
        const Vector3 p = inward.cwiseProduct(randomUnit(rng).cwiseAbs());
        const std::vector<Segment> segs{Segment{x0, p, 0.25*l, a}};
        const std::vector<Vector3> v{10*par.epsV*randomUnit(rng)};
        const std::vector<Vector3> w{Vector3::Zero()};
        SegmentLoads mesh, ref;
        mesh.reset(1);
        ref.reset(1);
        const int nm = walls.addLoads(segs, v, w, par, mesh);
        const int np = addWallLoads(segs, v, w, planes, {}, par, ref);
        ASSERT_EQ(nm, np) << "trial " << trial;
        nMulti += nm >= 2;
        expectSameLoads(mesh, ref, par.ev.force(-1.0), trial);
    }
    EXPECT_GT(nMulti, 1000);
}


TEST(wallMesh, convexStepEdgeIsOneContinuousContact)
{
    // A step: floor y = 0 for x < 0, step face x = 0 for -2l < y < 0, lower
    // floor y = -2l for x > 0 (z in [-2l, 2l]); the edge (0, 0, z) is
    // convex. A segment along z at distance c = 1.2 a from the wall is
    // moved over the floor, around the edge (a quarter circle) and down the
    // step face: always exactly one contact, of the magnitude F(0.2), normal
    // from the wall point to the axis
    Surface s;
    s.rectangle(Vector3(-2*l, 0, -2*l), Vector3(0, 0, 4*l), Vector3(2*l, 0, 0), 4, 4);
    s.rectangle(Vector3(0, -2*l, -2*l), Vector3(0, 2*l, 0), Vector3(0, 0, 4*l), 4, 4);
    s.rectangle(Vector3(0, -2*l, -2*l), Vector3(0, 0, 4*l), Vector3(2*l, 0, 0), 4, 4);
    s.merge();
    WallMesh walls(s.points, s.tris, 1.5*l);
    const ContactParameters par = parameters(0.0);
    const double c = 1.2*a;
    const double F = par.ev.force(c/a - 1.0);
    std::vector<WallMesh::Contact> out;
    for (int i = 0; i <= 300; ++i)
    {
        // Arc length along the offset path: floor (x from -l to 0), arc,
        // face (y from 0 to -l)
        const double t = -l + i*(2*l + 0.5*M_PI*c)/300;
        Vector3 x, n;
        if (t < 0)
        {
            x = Vector3(t, c, 0);
            n = Vector3(0, 1, 0);
        }
        else if (t < 0.5*M_PI*c)
        {
            const double phi = t/c;
            n = Vector3(std::sin(phi), std::cos(phi), 0);
            x = c*n;
        }
        else
        {
            x = Vector3(c, -(t - 0.5*M_PI*c), 0);
            n = Vector3(1, 0, 0);
        }
        const Segment A{x - Vector3(0, 0, 0.5*l), Vector3(0, 0, 1), l, a};
        ASSERT_EQ(walls.segmentContacts(A, Vector3::Zero(), Vector3::Zero(), par, out), 1)
            << "at t = " << t;
        EXPECT_NEAR(out[0].pc.fN, F, 1e-9*F) << "at t = " << t;
        EXPECT_NEAR((out[0].pc.n - n).norm(), 0.0, 1e-9) << "at t = " << t;
    }
}


TEST(wallMesh, curvedWallNearestContact)
{
    // The inside of a cylinder of radius R = 3 l (axis z, 24 facets of
    // 15 degrees, 6 rings): a capsule near the wall always has a contact
    // (no gap), the nearest one has the brute-force nearest distance (all
    // triangles), and no two kept contacts are one region (normals at less
    // than 30 degrees and wall points within 2 (1 + hCut) a: no facet edge
    // doubles the force). Segments along the axis (parallel to every
    // facet) have exactly one contact; a segment along the circumference
    // can rest on two facets with its two ends (4 a apart), two contacts
    const double R = 3*l;
    const int nTheta = 24;
    Surface s;
    for (int j = 0; j <= 6; ++j)
    {
        for (int i = 0; i < nTheta; ++i)
        {
            const double th = 2*M_PI*i/nTheta;
            s.points.push_back(Vector3(R*std::cos(th), R*std::sin(th), -3*l + j*l));
        }
    }
    for (int j = 0; j < 6; ++j)
    {
        for (int i = 0; i < nTheta; ++i)
        {
            const int p00 = j*nTheta + i;
            const int p10 = j*nTheta + (i + 1)%nTheta;
            const int p01 = p00 + nTheta;
            const int p11 = p10 + nTheta;
            // Normals toward the axis
            s.tris.push_back({p00, p01, p11});
            s.tris.push_back({p00, p11, p10});
        }
    }
    WallMesh walls(s.points, s.tris, 1.5*l);
    const ContactParameters par = parameters(0.0);
    const double range = par.ev.cutoffDistance(a, 0.0, a);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<WallMesh::Contact> out;
    int nTouching = 0;
    int nTwo = 0;
    for (int trial = 0; trial < 4000; ++trial)
    {
        const double th = 2*M_PI*U(rng);
        const double r = R - (0.6 + 1.2*U(rng))*a;
        // Along the axis, or tilted, or along the circumference
        Vector3 p = trial%3 == 0 ? Vector3(0, 0, 1)
          : trial%3 == 1 ? randomUnit(rng) : Vector3(-std::sin(th), std::cos(th), 0);
        const Vector3 mid(r*std::cos(th), r*std::sin(th), l*(U(rng) - 0.5));
        Segment A{mid - 0.2*l*p, p, 0.4*l, a};
        // Pull the segment in until its farthest-out point is at r
        const double rMax = std::max(A.x0.head<2>().norm(), A.end().head<2>().norm());
        A.x0 -= (rMax - r)*Vector3(std::cos(th), std::sin(th), 0);

        double dmin = HUGE_VAL;
        for (const auto& t : s.tris)
        {
            const SegmentTriangleClosest c = closestPointsSegmentTriangle
            (
                A, s.points[t[0]], s.points[t[1]], s.points[t[2]]
            );
            dmin = std::min(dmin, c.G.norm());
        }
        const int n = walls.segmentContacts(A, Vector3::Zero(), Vector3::Zero(), par, out);
        if (dmin < range*(1 - 1e-9))
        {
            ++nTouching;
            ASSERT_GE(n, 1) << "trial " << trial << ", dmin/a " << dmin/a;
            EXPECT_NEAR(out[0].d, dmin, 1e-12*a) << "trial " << trial;
            EXPECT_NEAR(out[0].pc.fN, par.ev.force(dmin/a - 1.0), 1e-9*par.ev.Aev);
            if (trial%3 == 0)
            {
                EXPECT_EQ(n, 1) << "trial " << trial << describe(out, a);
            }
            nTwo += n == 2;
            for (int i = 0; i < n; ++i)
            {
                for (int j = i + 1; j < n; ++j)
                {
                    EXPECT_FALSE
                    (
                        out[i].pc.n.dot(out[j].pc.n) > std::cos(M_PI/6)
                     && (out[i].pc.point - out[j].pc.point).norm() < 2*range
                    ) << "trial " << trial << describe(out, a);
                }
            }
        }
        else
        {
            ASSERT_EQ(n, 0) << "trial " << trial;
        }
    }
    EXPECT_GT(nTouching, 2000);
    std::cout << "    " << nTouching << " touching, " << nTwo << " with two contacts\n";
}


TEST(wallMesh, gridFindsEveryTriangleInRange)
{
    // Against brute force, with cells much smaller and much larger than
    // the triangles
    Surface s;
    s.rectangle(Vector3(-5*l, -5*l, 0), Vector3(10*l, 0, 0), Vector3(0, 10*l, 2*l), 13, 7);
    const ContactParameters par = parameters(0.0);
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> U(-6*l, 6*l);
    for (const double h : {0.1*l, 1.5*l, 30*l})
    {
        WallMesh walls(s.points, s.tris, h);
        std::vector<int> cand;
        for (int trial = 0; trial < 500; ++trial)
        {
            const Segment A{Vector3(U(rng), U(rng), 0.2*U(rng) + l), randomUnit(rng), l, a};
            const double range = par.ev.cutoffDistance(a, 0.0, a);
            walls.findTriangles
            (
                A.x0.cwiseMin(A.end()).array() - range,
                A.x0.cwiseMax(A.end()).array() + range,
                cand
            );
            for (std::size_t t = 0; t < s.tris.size(); ++t)
            {
                const auto& T = s.tris[t];
                const double d = closestPointsSegmentTriangle
                (
                    A, s.points[T[0]], s.points[T[1]], s.points[T[2]]
                ).G.norm();
                if (d < range)
                {
                    EXPECT_NE(std::find(cand.begin(), cand.end(), int(t)), cand.end())
                        << "cell " << h << ", trial " << trial;
                }
            }
        }
    }
}


TEST(wallMesh, badInput)
{
    const std::vector<Vector3> pts{Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)};
    EXPECT_THROW(WallMesh(pts, {{0, 1, 3}}, 1.0), std::invalid_argument);
    EXPECT_THROW(WallMesh(pts, {{0, 1, 2}}, 0.0), std::invalid_argument);
    WallMesh none(pts, {}, 1.0);
    std::vector<WallMesh::Contact> out;
    EXPECT_EQ
    (
        none.segmentContacts
        (
            Segment{Vector3(0, 0, 0), Vector3(1, 0, 0), 1.0, 0.1},
            Vector3::Zero(), Vector3::Zero(), parameters(0.0), out
        ),
        0
    );
}
