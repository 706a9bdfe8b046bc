#!/usr/bin/python3
"""The 2-D contact case (issue 9, defect 2): a mesh one cell thick in z
(z in [0.2, 0.3], empty front and back: mid-plane z0 = 0.25), walls
y = +-0.22 (wallPatches), x = +-2 open ("patch"), simple shear u = (y, 0, 0)
1/s. 30 fibers (4 segments, L 0.2, d 0.02, E 2e4: E/(eta gdot) 2e4, near
the Forgacs-Mason threshold, bent by contacts) seeded in the mid-plane at
random in-plane orientations in x in [-0.8, 0.8], ends |y| <= 0.205, axes at
least 2.4 a apart except for three pairs set touching (two side by side and
a T, axis distance 2.05 a, inside the cut-off 2.69 a). The rows overtake
one another and the fibers tumble, collide and touch the walls. Contacts
(excludedVolume, defaults), Coulomb friction mu 0.3, implicit linearHinge,
AB2, beadChain.

Within the stability limits of docs/model.md "Stability limits":
contact stiffness (AB2) V_F dt < a/B_ev with V_F = 4 gdot L = 0.8 m/s
(force chains): dt < 1.25e-3, dt = 1e-3; friction mu V_F < eps_v with the
isolated-contact V_F = gdot L/sqrt(3) = 0.115 m/s: eps_v = 0.05 m/s (the
default 0.1 gdot l = 0.005 m/s would violate it).

Argument 3, "crossing": add two pairs whose axes cross (a T whose stem
went through the bar, and an overlap of two ends: full overlap at the
start) and use a soft law (Bev 2: the full-overlap push is 55 Aev; with the default Bev 10
it is 4.9e8 Aev and flings the pair away). Planar mode pushes them apart in
the plane; in 3-D the push is along p_A x p_B = +-z.

Argument 3, "tilted": the 30 fibers of the first case seeded out of the
plane (p_z = +-0.06, as a random3D seeding or a 2-D run written before the
planar mode would give): the first step projects them into the plane of
each fiber's first segment centre."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, straight, segDist

case = sys.argv[1]
crossing = len(sys.argv) > 3 and sys.argv[3] == "crossing"
tilted = len(sys.argv) > 3 and sys.argv[3] == "tilted"
z0, L, n, d = 0.25, 0.2, 4, 0.02
a = d / 2
rng = np.random.default_rng(9)


def fiber(c, phi):
    p = np.array([np.cos(phi), np.sin(phi), 0.0])
    return straight(np.asarray(c, float) - 0.5 * L * p, p, L, n)


def apart(h, others, dmin):
    p = (h[-1] - h[0]) / L
    return all(segDist(h[0], p, L, g[0], (g[-1] - g[0]) / L, L) >= dmin
               for g in others)


fibers = []
# Touching pairs: the second parallel to the first, 2.05 a beside it, and
# one T: an end 2.05 a from the side of the other
for c, phi in (((-0.5, 0.1), 0.4), ((0.45, -0.1), 2.0)):
    m = np.array([-np.sin(phi), np.cos(phi), 0.0])
    fibers += [fiber((c[0], c[1], z0), phi),
               fiber(np.array((c[0], c[1], z0)) + 2.05 * a * m, phi)]
fibers += [fiber((0.0, 0.15, z0), 0.0),
           fiber((0.0, 0.15 - 2.05 * a - 0.5 * L, z0), 0.5 * np.pi)]
# Crossing pairs (the "crossing" variant only; their place is kept free in
# both): a T whose stem went 0.3 a through the bar (in the middle of the
# bar's segment 2, not at a hinge), and two ends overlapping at a corner
# (one end 0.2 a through the other fiber, 0.01 from its end)
def through(c, phi, arc, theta, depth):
    """the fiber at c, phi, and one at angle theta to it whose start went
    depth through its axis at arc length arc from its centre"""
    p = np.array([np.cos(phi), np.sin(phi), 0.0])
    q = np.array([np.cos(phi + theta), np.sin(phi + theta), 0.0])
    X = np.asarray(c, float) + arc * p
    return [fiber(c, phi), straight(X - depth * q, q, L, n)]


crossed = (through((-0.2, -0.05, z0), 0.3, 0.025, 1.3, 0.3 * a)
           + through((0.45, 0.12, z0), 2.6, 0.09, 1.0, 0.2 * a))
while len(fibers) < 30:
    c = rng.uniform((-0.8, -0.2), (0.8, 0.2))
    h = fiber((c[0], c[1], z0), rng.uniform(0, np.pi))
    if np.abs(h[:, 1]).max() > 0.22 - 1.5 * a:
        continue
    if apart(h, fibers + crossed, 2.4 * a):
        fibers.append(h)
contact = "excludedVolume nu 1; shearRateRef 1;"
if crossing:
    fibers += crossed
    # Aev = eta gdot l^2 (l = L/4) as before the default took the fiber
    # length: the full-overlap push 55 Aev = 3.4 eta gdot L^2 stays within
    # the guard's load bound 10 (3 pi/2) eta gdot L^2
    contact += " Bev 2; Aev 0.0025;"
if tilted:
    # Out of the plane by p_z = +-0.06 (hinges 0.3 a apart in z), the
    # centres in the mid-plane
    for f, h in enumerate(fibers):
        h[:, 2] += (1 - 2 * (f % 2)) * 0.3 * a * (np.arange(n + 1) - 0.5 * n)
cloud = cloudDict("flow simpleShear; shearRate 1; nu 1;",
                  material="rho 1; E 2e4; sigmaU 1e9;",
                  bending="linearHinge implicit true;",
                  contact=contact, friction="coulomb mu 0.3; epsV 0.05;",
                  wall="wallPatches")
makeCase(case, (-2, -0.22, 0.2), (2, 0.22, 0.3), (40, 4, 1),
         {"walls": ("wall", ["ymin", "ymax"]),
          "ends": ("patch", ["xmin", "xmax"]),
          "frontAndBack": ("empty", ["zmin", "zmax"])},
         fibers, d, cloud, endTime=3.0, deltaT=0.001, writeInterval=100,
         logInterval=100)
