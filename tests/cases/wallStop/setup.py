#!/usr/bin/python3
"""The wall case: a uniform flow u = (0, -0.1, 0) m/s drives two stiff
3-segment fibers (L 1.5, d 0.1) into the wall y = -0.5 of a closed box: one
lying flat (parallel to the wall), one tilted 30 degrees (cap first). The
flow passes through the wall (analytic), so only the wall contact can stop
them. Contacts and wallPlanes on (Aev = 0.25 N)."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, straight

case = sys.argv[1]
t = np.radians(30)
fibers = [straight((-1.6, 0.0, 0.0), (1, 0, 0), 1.5, 3),
          straight((0.3, -0.35, 0.1), (np.cos(t), np.sin(t), 0), 1.5, 3)]
cloud = cloudDict("flow uniform; U (0 -0.1 0); nu 1;",
                  material="rho 1; E 1e6; sigmaU 1e9;",
                  contact="excludedVolume nu 1; shearRateRef 1;",
                  wall="wallPlanes")
makeCase(case, (-2, -0.5, -0.5), (2, 0.5, 0.5), (8, 4, 4),
         {"walls": ("wall", ["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"])},
         fibers, 0.1, cloud, endTime=12.0, deltaT=0.01, writeInterval=100,
         logInterval=100)
