#!/usr/bin/python3
"""The outlet case: a uniform flow u = (1, 0, 0) m/s in a channel x in
[-2, 1] with an inlet and an outlet of type patch and walls (type wall, no
wall model, no contact); three rigid 3-segment fibers (L 0.6): the two
starting at x = 0.5 and 0 leave through the outlet within t = 1.5, the one
at x = -1.5 stays (it ends at x in [-0.3, 0.3])."""
import sys

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, straight

case = sys.argv[1]
fibers = [straight((0.2, 0.1, 0.0), (1, 0, 0), 0.6, 3),
          straight((-0.3, -0.1, 0.05), (1, 0.1, 0), 0.6, 3),
          straight((-1.8, 0.0, -0.05), (1, 0, 0.05), 0.6, 3)]
cloud = cloudDict("flow uniform; U (1 0 0); nu 1;",
                  material="rho 1; E 1e6; sigmaU 1e9;")
makeCase(case, (-2, -0.5, -0.5), (1, 0.5, 0.5), (15, 5, 5),
         {"walls": ("wall", ["ymin", "ymax", "zmin", "zmax"]),
          "inlet": ("patch", ["xmin"]), "outlet": ("patch", ["xmax"])},
         fibers, 0.1, cloud, endTime=1.5, deltaT=0.01, writeInterval=5,
         logInterval=10)
