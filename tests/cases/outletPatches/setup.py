#!/usr/bin/python3
"""The outletPatches case: the outlet test's channel (uniform u = (1, 0, 0)
m/s, x in [-2, 1], inlet xmin and outlet xmax of type patch, walls) with a
third patch of type patch, "top" (ymax, tangential flow: no outflow), and
two crossing planes, "upstream" (x = -1) and "mid" (x = 0.25), and two
faceZones of the mesh faces at x = 0.2 (system/topoSetDict), "lowerGate"
(y < 0.1: the three lower rows of faces) and "upperGate" (y > 0.1). Fibers as in
the outlet test: 0 and 1 reach x = 1 within t = 1.5, the centre of mass of
1 (y = -0.07) crosses x = 0.2, through lowerGate, at t = 0.2 and x = 0.25
at t = 0.25, that of 2 crosses x = -1 at t = 0.5 (it reaches x = 0.2 after
the end); 0 starts beyond x = 0.25.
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
    lowerGate { faceZone lowerGate; }
    upperGate { faceZone upperGate; }
}
""" + extra
makeCase(case, (-2, -0.5, -0.5), (1, 0.5, 0.5), (15, 5, 5),
         {"walls": ("wall", ["ymin", "zmin", "zmax"]),
          "top": ("patch", ["ymax"]),
          "inlet": ("patch", ["xmin"]), "outlet": ("patch", ["xmax"])},
         fibers, 0.1, cloud, endTime=1.5, deltaT=0.01, writeInterval=50,
         logInterval=10)

with open(f"{case}/system/topoSetDict", "w") as f:
    f.write("""FoamFile { version 2.0; format ascii; class dictionary; object topoSetDict; }
actions
(
    { name lowerGate; type faceSet; action new; source boxToFace;
      box (0.19 -0.6 -0.6) (0.21 0.05 0.6); }
    { name lowerGate; type faceZoneSet; action new; source setToFaceZone;
      faceSet lowerGate; }
    { name upperGate; type faceSet; action new; source boxToFace;
      box (0.19 0.05 -0.6) (0.21 0.6 0.6); }
    { name upperGate; type faceZoneSet; action new; source setToFaceZone;
      faceSet upperGate; }
);
""")
