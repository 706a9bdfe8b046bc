#!/usr/bin/python3
"""The contactBreakage case: flexible fibers in simple shear u = (gdot y, 0, 0)
(gdot 1) between two walls at rest (y = +-1.5, wallPatches), in a box
4 x 3 x 2 periodic (cyclic) in x and z: closed, no fiber can leave. The
fibers start near the compression axis (1, -1, 0)/sqrt(2) of the shear,
buckle and break at many hinges, also while they straddle the periodic
faces (a piece is then rebuilt in the other periodic image).
Contacts (excludedVolume), Coulomb friction, breakage (criticalAngle, every
step), implicit linearHinge bending and AB2 are all on.

Fibers: 120 straight-ish 5-segment fibers, L uniform in [2, 3] (segments
0.4-0.6, d 0.1: l > (2 + hc) a, nExcluded 1), a small zigzag (0.02 rad) so
that they buckle, placed without overlap (axis distance >= 1.05 d) by random
sequential addition with a fixed seed.
Material: E 300, sigmaU 6: theta_crit = 2 sigmaU l_h/(E d) = 0.16-0.24 rad.
dt 0.005 (gdot dt 0.005), 400 steps, clouds written every 10 steps."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, segDist

case = sys.argv[1]
endTime = 2.0
rng = np.random.default_rng(4)
d, a = 0.1, 0.05
X, Y, Z = 2.0, 1.5, 1.0          # box [-X, X] x [-Y, Y] x [-Z, Z]
nF, nSeg = 120, 5
fibers, segs = [], []
C0, L0 = np.zeros((nF*nSeg, 3)), np.zeros(nF*nSeg)
tries = 0
while len(fibers) < nF and tries < 100000:
    tries += 1
    L = rng.uniform(2.0, 3.0)
    th = -np.pi/4 + rng.normal(0, 0.25)          # near the compression axis
    ph = rng.normal(0, 0.15)
    p = np.array([np.cos(th)*np.cos(ph), np.sin(th)*np.cos(ph), np.sin(ph)])
    q = np.cross(p, [0, 0, 1.0])
    q /= np.linalg.norm(q)
    c = np.array([rng.uniform(-X, X), rng.uniform(-Y, Y), rng.uniform(-Z, Z)])
    h = [c - p*L/2]
    for k in range(nSeg):
        dk = p + 0.02*(-1)**k*q
        h.append(h[-1] + dk/np.linalg.norm(dk)*L/nSeg)
    h = np.array(h)
    lo = np.array([-X, -Y, -Z]) + a + 0.01
    if (h < lo).any() or (h > -lo).any():
        continue
    new = []
    for k in range(nSeg):
        pk = h[k + 1] - h[k]
        new.append((h[k], pk/np.linalg.norm(pk), np.linalg.norm(pk)))
    overlap = False
    if segs:
        for (x1, p1, l1) in new:
            # axes within 1.05 d need centres within (l0 + l1)/2 + 1.05 d
            c1 = x1 + 0.5*l1*p1
            near = np.nonzero(np.linalg.norm(C0[:len(segs)] - c1, axis=1)
                              < 0.5*(L0[:len(segs)] + l1) + 1.05*d)[0]
            if any(segDist(*segs[i], x1, p1, l1) < 1.05*d for i in near):
                overlap = True
                break
    if overlap:
        continue
    fibers.append(h)
    for (x1, p1, l1) in new:
        C0[len(segs)] = x1 + 0.5*l1*p1
        L0[len(segs)] = l1
        segs.append((x1, p1, l1))
if len(fibers) < nF:
    sys.exit(f"setup.py: placed only {len(fibers)} of {nF} fibers")

cloud = cloudDict("flow simpleShear; shearRate 1; nu 1;",
                  material="rho 1; E 300; sigmaU 6;",
                  bending="linearHinge implicit true;",
                  contact="excludedVolume nu 1; shearRateRef 1;",
                  friction="coulomb mu 0.3;",
                  wall="wallPatches",
                  breakage="criticalAngle breakagePeriod 1;")
# (fiberCases writes "type <type>;": the cyclic pair's neighbour rides along)
makeCase(case, (-X, -Y, -Z), (X, Y, Z), (16, 12, 8),
         {"walls": ("wall", ["ymin", "ymax"]),
          "left": ("cyclic; neighbourPatch right", ["xmin"]),
          "right": ("cyclic; neighbourPatch left", ["xmax"]),
          "back": ("cyclic; neighbourPatch front", ["zmin"]),
          "front": ("cyclic; neighbourPatch back", ["zmax"])},
         fibers, d, cloud, endTime=endTime, deltaT=0.005, writeInterval=10,
         logInterval=20)
