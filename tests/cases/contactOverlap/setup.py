#!/usr/bin/python3
"""The dense contact case: 14 stiff fibers (3 segments of 0.5, d = 0.1) at
random, non-overlapping places (axes >= 3a apart) and random orientations
close to the shear plane in a 3 x 0.8 x 0.4 region of a walled channel,
simple shear (rate 1): rows at different y collide. Contacts (defaults:
Aev = eta gdotRef l^2 = 0.25 N, Bev 10) and wallPlanes on."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, straight, segDist

case = sys.argv[1]
rng = np.random.default_rng(7)
fibers = []
while len(fibers) < 14:
    c = rng.uniform((-1.5, -0.35, -0.15), (1.5, 0.35, 0.15))
    phi = rng.uniform(0, np.pi)
    p = np.array([np.cos(phi), np.sin(phi), rng.uniform(-0.1, 0.1)])
    p /= np.linalg.norm(p)
    h = straight(c - 0.75 * p, p, 1.5, 3)
    if np.abs(h[:, 1]).max() > 0.42 or np.abs(h[:, 2]).max() > 0.22:
        continue
    ok = all(segDist(h[0], p, 1.5, g[0], (g[-1] - g[0]) / 1.5, 1.5) >= 0.15
             for g in fibers)
    if ok:
        fibers.append(h)
cloud = cloudDict("flow simpleShear; shearRate 1; nu 1;",
                  material="rho 1; E 1e6; sigmaU 1e9;",
                  bending="linearHinge implicit true;",
                  contact="excludedVolume nu 1; shearRateRef 1;",
                  wall="wallPlanes")
makeCase(case, (-4, -0.5, -0.3), (4, 0.5, 0.3), (16, 4, 2),
         {"walls": ("wall", ["ymin", "ymax", "zmin", "zmax"]),
          "ends": ("patch", ["xmin", "xmax"])},
         fibers, 0.1, cloud, endTime=6.0, deltaT=0.005, writeInterval=20,
         logInterval=50)
