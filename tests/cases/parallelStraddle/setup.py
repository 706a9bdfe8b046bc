#!/usr/bin/python3
"""The parallelStraddle case (3-D, so the persistent data path): simple
shear u = (y, 0, 0) in the box [-2, 2] x [-1, 1] x [-0.5, 0.5] (16 x 8 x 4
cells, the sides outlets), cut at x = 0 by the simple (2 1 1)
decomposition. Flexible fibers of 4 segments, d 0.05:
- fiber 0, L 1, centred at the origin (u = 0 there), tilted (1, 0.3, 0.1):
  its segments lie on both processors for the whole run (the centre stays
  at the origin; it turns by a few degrees per second);
- fiber 1, L 0.6, along x from x = -1.2 at y = 0.4: carried at 0.4 m/s
  across the cut (on processor 0, then across, then on processor 1);
- fiber 2, L 0.6, along x from x = 1.2 at y = -0.4 the other way;
- fiber 3, L 0.4, from (1.4, 0.05, 0) along (0.3, 1, 0.2): on processor 1,
  it leaves through the outlet x = 2 (a removal in a parallel run).
setup.py <case> <fiberCases dir> [cyclic]: with cyclic the x sides are a
cyclic pair and the cut is at y = 0 (simple (1 2 1)): fibers 1 and 2 then
cross the cyclic (each whole on one processor) and fiber 0 lies across the
cut. With stop: the cyclic box in uniform flow u = (0.5, 0, 0) with fiber 0
only, moved to x = 1.2: it reaches the cyclic while across the cut (a run
that must stop with a message). With frozen: the plain case with the flow
read from a frozen flow case <case>/../flow (the same mesh, U = (y, 0, 0)
at the cell centres, cellPoint; fibers 0-2): every processor reads it
whole."""
import os
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, straight

case = sys.argv[1]
variant = sys.argv[3] if len(sys.argv) > 3 else ""
flow = "flow simpleShear; shearRate 1; nu 1;"
if variant == "stop":
    fibers = [straight((1.2, -0.15, -0.05), (1, 0.3, 0.1), 0.6, 4)]
    flow = "flow uniform; U (0.5 0 0); nu 1;"
if variant in ("cyclic", "stop"):
    fibers = fibers if variant == "stop" else [
              straight((-0.45, -0.15, -0.05), (1, 0.3, 0.1), 1.0, 4),
              straight((1.5, 0.6, 0.1), (1, 0.2, 0), 0.4, 4),
              straight((-1.9, -0.6, -0.1), (1, -0.2, 0), 0.4, 4),
              straight((0.2, 0.9, 0.2), (0.3, -1, 0.2), 0.4, 4)]
    patches = {"sides": ("patch", ["ymin", "ymax", "zmin", "zmax"]),
               "left": ("cyclic; neighbourPatch right", ["xmin"]),
               "right": ("cyclic; neighbourPatch left", ["xmax"])}
    n = "(1 2 1)"
else:
    fibers = [straight((-0.45, -0.15, -0.05), (1, 0.3, 0.1), 1.0, 4),
              straight((-1.2, 0.4, 0.05), (1, 0.05, 0), 0.6, 4),
              straight((1.2, -0.4, -0.05), (-1, 0.05, 0), 0.6, 4),
              straight((1.4, 0.05, 0.0), (0.3, 1, 0.2), 0.4, 4)]
    patches = {"sides": ("patch", ["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"])}
    n = "(2 1 1)"
cloud = cloudDict(flow,
                  material="rho 1; E 1e4; sigmaU 1e9;")
lo, hi, cells = (-2, -1, -0.5), (2, 1, 0.5), (16, 8, 4)
if variant == "frozen":
    # (without fiber 3: a sample beyond the outlet stops a parallel run,
    # stage 1's rule for a sample outside a processor's flow mesh)
    fibers = fibers[:3]
    cloud = cloud.replace(
        "flowProvider { model analytic; analyticCoeffs { " + flow + " } }",
        'flowProvider { model frozen; frozenCoeffs { case "../flow";'
        " time latestTime; interpolation cellPoint; } }")
    flowCase = os.path.join(os.path.dirname(os.path.abspath(case)), "flow")
    makeCase(flowCase, lo, hi, cells, patches, [], 0.05, cloud, 1, 1, 1)
    with open(f"{flowCase}/constant/transportProperties", "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary;"
                " object transportProperties; }\ntransportModel Newtonian;\n"
                "nu 1;\n")
    os.makedirs(f"{flowCase}/0", exist_ok=True)
    with open(f"{flowCase}/0/U", "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class volVectorField;"
                " object U; }\ndimensions [0 1 -1 0 0 0 0];\n"
                f"internalField nonuniform List<vector>\n{np.prod(cells)}\n(\n")
        dy = (hi[1] - lo[1]) / cells[1]
        for k in range(cells[2]):
            for j in range(cells[1]):
                y = lo[1] + (j + 0.5) * dy
                f.write(f"({y!r} 0 0)\n" * cells[0])
        f.write(");\nboundaryField { sides { type zeroGradient; } }\n")
makeCase(case, lo, hi, cells, patches,
         fibers, 0.05, cloud, endTime=4.0, deltaT=0.01, writeInterval=100,
         logInterval=100)
with open(f"{case}/system/decomposeParDict", "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class dictionary;"
            f" object decomposeParDict; }}\nnumberOfSubdomains 2;\n"
            f"method simple;\ncoeffs {{ n {n}; }}\n")
