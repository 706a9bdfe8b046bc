#!/usr/bin/python3
"""The parallelBreakage case: tests/cases/breakage's buckling fiber (4
segments of 0.5, d 0.1, slightly zigzag, along the compression axis y of a
planar extension of rate 1) twice, mirrored, centred at x = -1 and x = +1:
on the two processors of the simple (2 1 1) decomposition (cut at x = 0),
carried away from the cut (u_x = x). Both buckle and break in the same steps,
so both processors make new pieces at once (their ids must not collide). No
contacts (not in parallel yet)."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict

case = sys.argv[1]
fibers = []
for side in (-1.0, 1.0):
    h = [np.array([side, -1.0, 0.0])]
    for phi in [0.01, -0.01, 0.01, -0.01]:
        h.append(h[-1] + 0.5 * np.array([side * np.sin(phi), np.cos(phi), 0.0]))
    fibers.append(np.array(h))
cloud = cloudDict("flow planarExtension; rate 1; nu 1;",
                  material="rho 1; E 1e3; sigmaU 20;",
                  bending="linearHinge implicit true;",
                  breakage="criticalAngle breakagePeriod 1;")
makeCase(case, (-5, -1.5, -0.5), (5, 1.5, 0.5), (20, 6, 2),
         {"sides": ("patch", ["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"])},
         fibers, 0.1, cloud, endTime=1.0, deltaT=0.002, writeInterval=10,
         logInterval=25)
with open(f"{case}/system/decomposeParDict", "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class dictionary;"
            " object decomposeParDict; }\nnumberOfSubdomains 2;\n"
            "method simple;\ncoeffs { n (2 1 1); }\n")
