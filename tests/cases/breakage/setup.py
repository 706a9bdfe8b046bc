#!/usr/bin/python3
"""The breakage case: one flexible fiber (4 segments of 0.5, d 0.1, slightly
zigzag) along the compression axis y of a planar extension (rate 1): it
buckles, the hinges bend past theta_crit = 2 sigmaU l_h/(E d) = 0.2 rad and
break. Contacts on (the pieces of a split start touching at the cut)."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict

case = sys.argv[1]
h = [np.array([0.0, -1.0, 0.0])]
for k, phi in enumerate([0.01, -0.01, 0.01, -0.01]):
    h.append(h[-1] + 0.5 * np.array([np.sin(phi), np.cos(phi), 0.0]))
cloud = cloudDict("flow planarExtension; rate 1; nu 1;",
                  material="rho 1; E 1e3; sigmaU 20;",
                  bending="linearHinge implicit true;",
                  contact="excludedVolume nu 1; shearRateRef 1;",
                  breakage="criticalAngle breakagePeriod 1;")
makeCase(case, (-5, -1.5, -0.5), (5, 1.5, 0.5), (20, 6, 2),
         {"sides": ("patch", ["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"])},
         [np.array(h)], 0.1, cloud, endTime=1.5, deltaT=0.002, writeInterval=10,
         logInterval=25)
