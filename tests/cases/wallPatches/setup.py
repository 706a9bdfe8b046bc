#!/usr/bin/python3
"""The wallPatches cases.

step: a channel with a backward-facing step and a curved floor (blockMesh,
z in [-0.4, 0.4], one patch "walls" around it all): upstream x in [-2, 0],
y in [0, 1]; downstream x in [0, 2], from the arc floor (through (0, -1),
(1, -1.25), (2, -1), 8 facets) up to y = 1. The step edge (0, 0, z) is a
convex wall edge (the domain is not convex: wallPlanes refuses it), the
floor is curved, and the floor meets the step face and the end wall x = 2
in concave corners. A uniform analytic flow u = (0.2, -0.15, 0) m/s (it
passes through the walls: only the wall contact stops the fibers) drives
four stiff 3-segment fibers (L 0.9, d 0.1) onto the upper floor, along it,
over the step edge, onto the curved floor and into the corner at x = 2.

flatPlanes, flatPatches: the same flat-wall case with wallPlanes and with
wallPatches: a closed box [-2, 2] x [-0.5, 0.5]^2, u = (0.08, -0.1, 0),
a flat and a tilted fiber pushed onto y = -0.5 and sliding along it with
Coulomb friction (mu 0.3)."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, straight, write

case, which = sys.argv[1], sys.argv[3]

if which == "step":
    fibers = [straight((-1.3, 0.5, -0.2), (1, 0, 0), 0.9, 3),
              straight((-1.2, 0.85, 0.2), (1, -0.3, 0), 0.9, 3),
              straight((-0.6, 0.25, 0.0), (0.8, 0.5, 0.3), 0.9, 3),
              straight((-1.3, 0.2, -0.1), (0.8, 0.1, 0.3), 0.9, 3)]
    cloud = cloudDict("flow uniform; U (0.2 -0.15 0); nu 1;",
                      material="rho 1; E 1e6; sigmaU 1e9;",
                      # (Aev eta gdot l^2, l = 0.3 m: the scale the case was set up with)
                      contact="excludedVolume nu 1; shearRateRef 1; Aev 0.09;",
                      wall="wallPatches")
    # Found by the stability guard (fiberStepGuard): fiber 2, pressed into
    # the corner of the curved floor and the wall z = -0.4, reaches |v - u|
    # = 2.8 m/s (11 |u|) near t = 12.76, at a seventh of the documented
    # contact limit. Diagnosed (issue 9): a period-2 oscillation of its end
    # segment (hinge angle 0.0133 / 0.0157 / 0.0134 ... rad on alternate
    # steps, w growing 15 % a step): the explicit contact is unstable
    # because it is loaded. The contact stiffness is dF/d delta = (B_ev/a)
    # F, and this flow passes THROUGH the walls, so the fiber's whole drag,
    # about 9 beads x 6 pi eta a |u| = 1.1 N, holds it on them: F ~ 12 A_ev
    # (A_ev = 0.09 N), up to twelve times the stiffness the documented
    # rule assumes (its limit / 12 = 1.4e-3 s, an estimate: the load is
    # shared by two walls and three segments). Measured with the guard
    # stopping: deltaT 1e-3, 1.5e-3 and 2e-3 s run to the end, 2.5e-3 s
    # (this case) stops at t = 12.76. In a
    # real flow the velocity is tangential at walls and no such load
    # arises (pitzDailyScene, gateContraction), so a start-up rule with
    # the full drag as the load would be far too strict; the per-step guard
    # is what catches it (it stops the run by default). Here it warns, so
    # that the rest of the test (no segment lost or beyond a wall) runs on
    cloud += "guard { stop false; }\n"
    makeCase(case, (-2, -1, -0.4), (2, 1, 0.4), (1, 1, 1), {}, fibers, 0.1,
             cloud, endTime=14.0, deltaT=0.0025, writeInterval=80,
             logInterval=800)
    # The step channel: 2-D points i at z = -0.4 (vertex i) and +0.4 (i + 8)
    xy = [(-2, 0), (0, 0), (0, 1), (-2, 1), (0, -1), (2, -1), (2, 0), (2, 1)]
    verts = [(x, y, z) for z in (-0.4, 0.4) for x, y in xy]
    faces = ["(0 8 11 3)", "(0 1 9 8)", "(3 11 10 2)", "(0 3 2 1)", "(8 9 10 11)",
             "(4 12 9 1)", "(5 6 14 13)", "(4 5 13 12)", "(4 1 6 5)", "(12 13 14 9)",
             "(6 7 15 14)", "(2 10 15 7)", "(1 2 7 6)", "(9 14 15 10)"]
    write(f"{case}/system/blockMeshDict", "system", "blockMeshDict",
          "scale 1;\nvertices (" + " ".join("(%r %r %r)" % v for v in verts) + ");\n"
          "blocks (\n"
          "    hex (0 1 2 3 8 9 10 11) (8 4 4) simpleGrading (1 1 1)\n"
          "    hex (4 5 6 1 12 13 14 9) (8 4 4) simpleGrading (1 1 1)\n"
          "    hex (1 6 7 2 9 14 15 10) (8 4 4) simpleGrading (1 1 1)\n);\n"
          "edges (\n    arc 4 5 (1 -1.25 -0.4)\n    arc 12 13 (1 -1.25 0.4)\n);\n"
          "boundary\n(\n    walls { type wall; faces (" + " ".join(faces) + "); }\n);\n")
else:
    model = {"flatPlanes": "wallPlanes", "flatPatches": "wallPatches"}[which]
    t = np.radians(30)
    fibers = [straight((-1.6, -0.3, 0.0), (1, 0, 0), 1.5, 3),
              straight((0.2, -0.35, 0.1), (np.cos(t), np.sin(t), 0), 1.5, 3)]
    cloud = cloudDict("flow uniform; U (0.08 -0.1 0); nu 1;",
                      material="rho 1; E 1e6; sigmaU 1e9;",
                      # (Aev eta gdot l^2, l = 0.5 m: the scale the case was set up with)
                      contact="excludedVolume nu 1; shearRateRef 1; Aev 0.25;",
                      friction="coulomb mu 0.3;",
                      wall=model)
    makeCase(case, (-2, -0.5, -0.5), (2, 0.5, 0.5), (8, 4, 4),
             {"walls": ("wall", ["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"])},
             fibers, 0.1, cloud, endTime=8.0, deltaT=0.01, writeInterval=50,
             logInterval=100)
