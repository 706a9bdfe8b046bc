#!/usr/bin/python3
"""Contacts across two cyclic pairs at once (the diagonal image): a 4 mm
cell cyclic in x and z, walls in y, no flow (uniform U = 0), two stiff
fibers along y (d 0.4 mm, L 2 mm) at the corners (0.15, 0.15) mm and
(3.85, 3.85) mm of x-z. They come within 0.424 mm = 2.12 a only through
the image shifted by (-Lx, 0, -Lz); along x or z alone they are 3.7 mm
apart. The contact (cut-off 2.69 a) pushes them apart along (1, 0, 1):
the check asks that both moved away from the other's image, by equal x
and z amounts (to 1e-3), in opposite senses. Without the diagonal image
they would not move at all (no flow, no other contact).
Usage: diagonal.py write CASE FIBERCASES | diagonal.py check CASE FIBERCASES"""
import sys

import numpy as np

sys.path.insert(0, sys.argv[3])
from fiberCases import makeCase, cloudDict, straight, times, readCloud  # noqa: E402

case = sys.argv[2]
Lb = 4e-3
centres = [np.array([0.15e-3, 0.0, 0.15e-3]), np.array([3.85e-3, 0.0, 3.85e-3])]
if sys.argv[1] == "write":
    fibers = [straight(c - np.array([0, 1e-3, 0]), (0, 1, 0), 2e-3, 4)
              for c in centres]
    cloud = cloudDict("flow uniform; U (0 0 0); nu 0.0125773195876289;",
                      material="rho 970; E 2e9; sigmaU 1e15;",
                      bending="linearHinge implicit true;",
                      contact="excludedVolume shearRateRef 0.5;")
    makeCase(case, (0, -2e-3, 0), (Lb, 2e-3, Lb), (4, 4, 4),
             {"walls": ("wall", ["ymin", "ymax"]),
              "left": ("cyclic; neighbourPatch right", ["xmin"]),
              "right": ("cyclic; neighbourPatch left", ["xmax"]),
              "back": ("cyclic; neighbourPatch front", ["zmin"]),
              "front": ("cyclic; neighbourPatch back", ["zmax"])},
             fibers, 0.4e-3, cloud, endTime=0.2, deltaT=0.001,
             writeInterval=200, logInterval=100)
    sys.exit(0)

last = times(case)[-1]
c = readCloud(case, last)
moved = []
for f in (0, 1):
    k = np.where(c["fiberId"].astype(int) == f)[0]
    x = c["startHinge"][k] + 0.5*c["direction"][k]*c["length"][k][:, None]
    # wrapped back next to the start (the cell is periodic in x and z)
    m = x.mean(axis=0) - centres[f]
    m[[0, 2]] -= Lb*np.round(m[[0, 2]]/Lb)
    moved.append(m)
a, b = moved
print(f"diagonal: fiber 0 moved {a} m, fiber 1 moved {b} m")
# fiber 0's neighbour is fiber 1's image at (-0.15, -0.15) mm: pushed
# towards +x +z, fiber 1 towards -x -z (1e-7 m: 250 times the roundoff of
# the written positions, 15 digits of 4e-3 m, below the 2e-6 m moved)
ok = (a[0] > 1e-7 and a[2] > 1e-7 and b[0] < -1e-7 and b[2] < -1e-7
      and abs(a[0] - a[2]) <= 1e-3*abs(a[0]) and abs(b[0] - b[2]) <= 1e-3*abs(b[0]))
if not ok:
    print("FAILED: the pair across the diagonal image did not repel along (1, 0, 1)")
    sys.exit(1)
print("diagonal: passed")
