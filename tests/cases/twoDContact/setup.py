#!/usr/bin/python3
"""The 2-D contact case (issue 9, defect 2): a mesh one cell thick in z
(z in [0.2, 0.3], empty front and back, mid-plane z = 0.25), walls x = +-1
(wallPatches), y = +-0.5 open ("patch", inflow), planar extension
u = (x, -y, 0) 1/s: the fibers come in along y and are driven along x onto
the walls, where they pile up; those near x = 0 are squeezed together along
y. 30 flexible fibers (4 segments, L 0.2, d 0.02, E 2e4: E/(eta gdot) 2e4)
seeded in the mid-plane at random in-plane orientations, axes at least
2.4 a apart except for three pairs set touching (axis distance 2.05 a,
inside the cut-off 2.69 a). Contacts (excludedVolume, defaults), Coulomb
friction mu 0.3, implicit linearHinge, AB2, beadChain.

Argument 3, "crossing": add two pairs whose axes cross (full overlap) with
a soft contact law (Bev 2) so that the full-overlap push is moderate (55
Aev); with the default Bev 10 it is 4.9e8 Aev and flings the pair away."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, straight, segDist

case = sys.argv[1]
crossing = len(sys.argv) > 3 and sys.argv[3] == "crossing"
z0, L, n, d = 0.25, 0.2, 4, 0.02
a = d / 2
rng = np.random.default_rng(9)


def fiber(c, phi):
    p = np.array([np.cos(phi), np.sin(phi), 0.0])
    return straight(np.asarray(c) - 0.5 * L * p, p, L, n)


def apart(h, others, dmin):
    p = (h[-1] - h[0]) / L
    return all(segDist(h[0], p, L, g[0], (g[-1] - g[0]) / L, L) >= dmin
               for g in others)


fibers = []
# Touching pairs: the second parallel to the first, 2.05 a beside it, and
# one T: an end 2.05 a from the side of the other
for c, phi in (((-0.5, 0.3), 0.4), ((0.45, -0.25), 2.0)):
    h = fiber((c[0], c[1], z0), phi)
    m = np.array([-np.sin(phi), np.cos(phi), 0.0])
    fibers += [h, fiber(np.array((c[0], c[1], z0)) + 2.05 * a * m, phi)]
h = fiber((0.0, 0.35, z0), 0.0)
fibers += [h, fiber((0.0, 0.35 - 2.05 * a - 0.5 * L, z0), 0.5 * np.pi)]
# Crossing pairs (the "crossing" variant only; their place is kept free in
# both): an X at the centres, and one crossing 0.08 from the first's centre
# and 0.03 from the second's end
p1, p2 = np.array([np.cos(2.6), np.sin(2.6), 0]), np.array([np.cos(0.9), np.sin(0.9), 0])
P = np.array((0.25, 0.1, z0)) + 0.08 * p1
crossed = [fiber((-0.2, -0.05, z0), 0.3), fiber((-0.2, -0.05, z0), 1.6),
           fiber((0.25, 0.1, z0), 2.6), fiber(P + 0.07 * p2, 0.9)]
while len(fibers) < 30:
    c = rng.uniform((-0.8, -0.42), (0.8, 0.42))
    h = fiber((c[0], c[1], z0), rng.uniform(0, np.pi))
    if np.abs(h[:, 0]).max() > 0.9 or np.abs(h[:, 1]).max() > 0.45:
        continue
    if apart(h, fibers + crossed, 2.4 * a):
        fibers.append(h)
contact = "excludedVolume nu 1; shearRateRef 1;"
if crossing:
    fibers += crossed
    contact += " Bev 2;"
cloud = cloudDict("flow planarExtension; rate 1; nu 1;",
                  material="rho 1; E 2e4; sigmaU 1e9;",
                  bending="linearHinge implicit true;",
                  contact=contact, friction="coulomb mu 0.3;",
                  wall="wallPatches")
makeCase(case, (-1, -0.5, 0.2), (1, 0.5, 0.3), (20, 10, 1),
         {"walls": ("wall", ["xmin", "xmax"]),
          "ends": ("patch", ["ymin", "ymax"]),
          "frontAndBack": ("empty", ["zmin", "zmax"])},
         fibers, d, cloud, endTime=2.0, deltaT=0.001, writeInterval=100,
         logInterval=200)
