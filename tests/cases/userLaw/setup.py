#!/usr/bin/python3
"""Two copies of the breakage case (tests/cases/breakage/setup.py: a
buckling fiber of 4 segments of 0.5, d 0.1, E 1e3 in planar extension):
  criticalAngle/  breakage criticalAngle, sigmaU 20: theta_c = 2 sigmaU
                  l_h/(E d) = 2*20*0.5/(1e3*0.1) = 0.2 rad, the same double
                  as the literal 0.2 (each operation exact but the last,
                  20/100, correctly rounded, as is the literal);
  fixedAngle/     breakage fixedAngle, angle 0.2, from the user library
                  libfixedAngleBreakage.so (libs in controlDict), sigmaU
                  1e15 (the material's critical angle never reached).
Both laws cut the same hinges on the same steps, so the written clouds
must be identical byte for byte.
usage: setup.py <runDir> <fiberCases dir>"""
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict

run = sys.argv[1]
h = [np.array([0.0, -1.0, 0.0])]
for phi in [0.01, -0.01, 0.01, -0.01]:
    h.append(h[-1] + 0.5 * np.array([np.sin(phi), np.cos(phi), 0.0]))
for name, material, breakage in (
        ("criticalAngle", "rho 1; E 1e3; sigmaU 20;", "criticalAngle breakagePeriod 1;"),
        ("fixedAngle", "rho 1; E 1e3; sigmaU 1e15;", "fixedAngle angle 0.2;")):
    cloud = cloudDict("flow planarExtension; rate 1; nu 1;", material=material,
                      bending="linearHinge implicit true;",
                      contact="excludedVolume nu 1; shearRateRef 1;",
                      breakage=breakage)
    case = f"{run}/{name}"
    makeCase(case, (-5, -1.5, -0.5), (5, 1.5, 0.5), (20, 6, 2),
             {"sides": ("patch", ["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"])},
             [np.array(h)], 0.1, cloud, endTime=1.5, deltaT=0.002, writeInterval=50,
             logInterval=25)
    if name == "fixedAngle":
        with open(f"{case}/system/controlDict", "a") as f:
            f.write('libs ("libfixedAngleBreakage.so");\n')
