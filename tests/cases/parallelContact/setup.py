#!/usr/bin/python3
"""The parallelContact case (docs/parallel.md, stage 3): contacts across the
processor cut. Simple shear u = (y, 0, 0) in the box [0, 4] x [-1.5, 1.5]
x [0, 0.6] (16 x 12 x 3 cells), outlets at the x ends, z cyclic (pairs
across it through the periodic image), flat walls y = -1.5 and
y = 1.5 (two wall patches, wallPlanes), cut at y = 0 by simple (1 2 1), so
each cyclic pair lies within each processor and each wall on one
processor, farther than a fiber length plus the cut-off from the other
(which has no plane of it: fiberParallel::checkWallReach).
64 flexible fibers of 8 segments, L 1, d 0.08 (4.5 % by volume), placed
by random sequential addition (axes at least 1.3 d apart, periodic images
included) with a fixed seed, four of them placed:
- two fibers along x at y = +-0.05 over each other (gap 0.5 a, inside the
  cut-off gap 0.69 a): a contact across the cut from the first step;
- a fiber across the cut tilted (1, 0.6, 0.05) near the box's centre (its
  segments on both processors: stage 2), and one along x at y = 1.44 (gap
  0.5 a to the wall: a wall contact).
The fibers whose centre lies within 0.55 of the cut are placed with x in
[1.3, 2.7]: moving at most 0.55 m/s for 1 s, a fiber that may lie across
the cut stays clear of the outlets (a fiber across processors may not
meet a boundary patch, stage 2's stop). Not x cyclic: a fiber wrapped
through a cyclic is written with a start hinge that differs from serial
in the last digit (docs/parallel.md), and the next gather reads it. excludedVolume (implicit) with
coulomb mu 0.3, beadChain, AB2, implicit bending; dt 0.01, 100 steps,
writes every 25.
    setup.py <case> <fiberCases dir> [near]
With near the box is [-1, 1] in y (the wall fiber at y = 0.94, 40 fibers):
each processor lies within a fiber length plus the cut-off of the other's
wall, which it has no plane of, and the parallel run must stop
(tests/cases/parallelMessage)."""
import sys

import numpy as np

case, lib = sys.argv[1:3]
near = sys.argv[3:4] == ["near"]
sys.path.insert(0, lib)
from fiberCases import makeCase, straight

L, D, NSEG, N = 1.0, 0.08, 8, 40 if near else 64
H = 1.0 if near else 1.5
lo, hi = np.array([0.0, -H, 0.0]), np.array([4.0, H, 0.6])
box = hi - lo
periodic = np.array([False, False, True])


def image(d):
    """d minus the whole box lengths on the periodic axes (minimum image)"""
    return d - periodic * box * np.round(d / box)


def points(h):
    """Points along the axis, 1/32 L apart"""
    t = np.linspace(0.0, 1.0, 33)[:, None]
    return h[0] + t * (h[-1] - h[0]) if len(h) == 2 else np.concatenate(
        [h[i] + np.linspace(0.0, 1.0, 5)[:-1, None] * (h[i + 1] - h[i])
         for i in range(len(h) - 1)] + [h[-1:]])


def clear(h, placed, gap):
    """The axes of h farther than d + gap from the placed fibers' (points
    1/32 L apart: the distance found is within 1/64 L = 0.2 d of the true
    one, less than the gap 0.3 d)"""
    if not placed:
        return True
    d = image(points(h)[:, None, :] - np.concatenate(placed)[None, :, :])
    return np.min(np.linalg.norm(d, axis=2)) > D + gap


fixed = [straight((1.4, 0.05, 0.3), (1, 0, 0), L, NSEG),
         straight((1.6, -0.05, 0.3), (1, 0, 0), L, NSEG),
         straight((1.55, -0.30, 0.08), (1, 0.6, 0.05), L, NSEG),
         straight((0.3, 0.94 if near else 1.44, 0.3), (1, 0, 0), L, NSEG)]
placed = [points(h) for h in fixed]
fibers = list(fixed)
rng = np.random.default_rng(7)
tries = 0
while len(fibers) < N:
    tries += 1
    if tries > 200000:
        sys.exit("setup.py: could not place the fibers")
    p = rng.normal(size=3)
    p[2] *= 0.2                       # mostly in the shear plane
    p /= np.linalg.norm(p)
    c = lo + rng.random(3) * box
    if abs(c[1]) < 0.55:
        c[0] = 1.3 + 1.4 * rng.random()
    h = straight(c - 0.5 * L * p, p, L, NSEG)
    # (inside the box: fiberSeed takes segment centres in the mesh)
    if np.any(np.abs(h[:, 1]) > hi[1] - 0.75 * D) or np.any(h < lo) \
            or np.any(h > hi):
        continue
    if clear(h, placed, 0.3 * D):
        placed.append(points(h))
        fibers.append(h)

cloud = ("material { rho 1; E 1e5; sigmaU 1e9; }\n"
         "hydrodynamics { model beadChain; }\n"
         "flowProvider { model analytic; analyticCoeffs { flow simpleShear;"
         " shearRate 1; nu 1; } }\n"
         "integrator { model adamsBashforth2; }\n"
         "bending { model linearHinge; linearHingeCoeffs { implicit true; } }\n"
         "contact { model excludedVolume; excludedVolumeCoeffs {"
         " shearRateRef 1; treatment implicit; } }\n"
         "friction { model coulomb; coulombCoeffs { mu 0.3; } }\n"
         "wall { model wallPlanes; }\n"
         "breakage { model none; }\n")
makeCase(case, tuple(lo), tuple(hi), (16, 8 if near else 12, 3),
         {"ends": ("patch", ["xmin", "xmax"]),
          "back": ("cyclic; neighbourPatch front", ["zmin"]),
          "front": ("cyclic; neighbourPatch back", ["zmax"]),
          "bottom": ("wall", ["ymin"]),
          "top": ("wall", ["ymax"])},
         fibers, D, cloud, endTime=1.0, deltaT=0.01, writeInterval=25,
         logInterval=25)
with open(f"{case}/system/decomposeParDict", "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class dictionary;"
            " object decomposeParDict; }\nnumberOfSubdomains 2;\n"
            "method simple;\ncoeffs { n (1 2 1); }\n")
