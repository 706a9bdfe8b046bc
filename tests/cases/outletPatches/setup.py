#!/usr/bin/python3
"""The outletPatches case: the outlet test's channel (uniform u = (1, 0, 0)
m/s, x in [-2, 1], inlet xmin and outlet xmax of type patch, walls) with a
third patch of type patch, "top" (ymax, tangential flow: no outflow), and
two crossing planes, "upstream" (x = -1) and "mid" (x = 0.25). Fibers as in
the outlet test: 0 and 1 reach x = 1 within t = 1.5, the centre of mass of
1 crosses x = 0.25 at t = 0.25, that of 2 crosses x = -1 at t = 0.5.
argv[3]: extra lines for constant/fiberCloudProperties."""
import sys

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, straight

case = sys.argv[1]
extra = sys.argv[3] if len(sys.argv) > 3 else ""
fibers = [straight((0.2, 0.1, 0.0), (1, 0, 0), 0.6, 3),
          straight((-0.3, -0.1, 0.05), (1, 0.1, 0), 0.6, 3),
          straight((-1.8, 0.0, -0.05), (1, 0, 0.05), 0.6, 3)]
cloud = cloudDict("flow uniform; U (1 0 0); nu 1;",
                  material="rho 1; E 1e6; sigmaU 1e9;")
cloud += """
crossings
{
    upstream { point (-1 0 0); normal (1 0 0); }
    mid { point (0.25 0 0); normal (1 0 0); }
}
""" + extra
makeCase(case, (-2, -0.5, -0.5), (1, 0.5, 0.5), (15, 5, 5),
         {"walls": ("wall", ["ymin", "zmin", "zmax"]),
          "top": ("patch", ["ymax"]),
          "inlet": ("patch", ["xmin"]), "outlet": ("patch", ["xmax"])},
         fibers, 0.1, cloud, endTime=1.5, deltaT=0.01, writeInterval=50,
         logInterval=10)
