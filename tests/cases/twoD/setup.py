#!/usr/bin/python3
"""The 2-D case: a mesh one cell thick in z (empty front and back), simple
shear, two flexible 3-segment fibers in the plane z = 0 (one rotating through
the compressive quadrant), contacts on."""
import sys

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, straight

case = sys.argv[1]
fibers = [straight((-0.6, 0.1, 0.0), (1, 0.3, 0), 1.2, 3),
          straight((0.3, -0.1, 0.0), (1, -0.5, 0), 0.9, 3)]
cloud = cloudDict("flow simpleShear; shearRate 1; nu 1;",
                  material="rho 1; E 1e4; sigmaU 1e9;",
                  contact="excludedVolume nu 1; shearRateRef 1;",
                  wall="wallPlanes")
makeCase(case, (-3, -0.6, -0.05), (3, 0.6, 0.05), (30, 6, 1),
         {"walls": ("wall", ["ymin", "ymax"]),
          "ends": ("patch", ["xmin", "xmax"]),
          "frontAndBack": ("empty", ["zmin", "zmax"])},
         fibers, 0.1, cloud, endTime=3.0, deltaT=0.005, writeInterval=100,
         logInterval=50)
