#!/usr/bin/python3
"""Dense contact cells for the overlap bound (issue 11, section 3), small:
  random16: 60 nylon fibers as in Folgar's cell (L 6.35 mm, d 0.4 mm,
            16 segments, E 2 GPa), random 3-D, 16 % by volume (packing grow),
            box 9.9 x 6.8 x 6.8 mm;
  planar35: 120 SMC-like bundles (d 0.5 mm, L 12.5 mm, 8 segments, E 11.7 MPa),
            aligned with x (the flow) on fiberSeed's lattice, 35 % by
            volume, in a gap of 8 bundle diameters.
Both: x cyclic, walls in y and z (wallPlanes), simple shear 0.5 1/s,
eta 12.2 Pa s, beadChain, AB2, implicit bending, excludedVolume defaults
with treatment implicit, coulomb mu 0.5, gdot dt = 0.01 (the issue's
target), to strain 2.
    setup.py <case> <fiberCases dir> <random16|planar35>"""
import math
import sys

case, lib, mode = sys.argv[1:4]
sys.path.insert(0, lib)
from fiberCases import makeCase, write

GDOT, ETA = 0.5, 12.2
if mode == "random16":
    L, D, NSEG, E, PHI, N = 6.35e-3, 0.4e-3, 16, 2e9, 0.16, 60
    v = N * math.pi * (D / 2) ** 2 * L / PHI
    h = (v / (9.9 / 6.8)) ** (1 / 3)
    lx, ly, lz = 9.9 / 6.8 * h, h, h
    orient = "orientation { type random3D; }\npacking grow;\n" \
        "growCoeffs { maxSweeps 40000; logEvery 1000; startScale 0.6; maxGrowth 0.005; }\n"
else:
    L, D, NSEG, E, PHI, N = 12.5e-3, 0.5e-3, 8, 11.7e6, 0.35, 120
    lz = 8 * D
    v = N * math.pi * (D / 2) ** 2 * L / PHI
    lx = ly = math.sqrt(v / lz)
    lx = max(lx, 2.6 * L)
    ly = v / (lx * lz)
    # Aligned with the flow on a lattice (a random planar state at 35 %
    # jams in fiberSeed's packing: at 7 % random, 33 % within +-15 degrees,
    # 45 % of 46 within +-6 degrees; it needs the pre-compression of the
    # SMC tutorial)
    orient = "orientation { type aligned; direction (1 0 0); }\npacking lattice;\n"

cloud = (f"material {{ rho 1000; E {E!r}; sigmaU 1e12; }}\n"
         "hydrodynamics { model beadChain; }\n"
         f"flowProvider {{ model analytic; analyticCoeffs {{ flow simpleShear;"
         f" shearRate {GDOT!r}; nu {ETA / 1000!r}; }} }}\n"
         "integrator { model adamsBashforth2; }\n"
         "bending { model linearHinge; linearHingeCoeffs { implicit true; } }\n"
         f"contact {{ model excludedVolume; excludedVolumeCoeffs {{"
         f" shearRateRef {GDOT!r}; treatment implicit; }} }}\n"
         "friction { model coulomb; coulombCoeffs { mu 0.5; } }\n"
         "wall { model wallPlanes; }\n"
         "breakage { model none; }\n")
dt = 0.01 / GDOT
makeCase(case, (0, -ly / 2, -lz / 2), (lx, ly / 2, lz / 2),
         (max(2, int(lx / 2e-3)), max(2, int(ly / 2e-3)), max(1, int(lz / 2e-3))),
         {"left": ("cyclic; neighbourPatch right", ["xmin"]),
          "right": ("cyclic; neighbourPatch left", ["xmax"]),
          "walls": ("wall", ["ymin", "ymax", "zmin", "zmax"])},
         [], D, cloud, endTime=2.0 / GDOT, deltaT=dt, writeInterval=10,
         logInterval=20)
m = 1.05 * D / 2
write(f"{case}/system/fiberSeedDict", "system", "fiberSeedDict", f"""
cloud fiberCloud;
method box;
boxCoeffs {{ min ({m!r} {-ly / 2 + m!r} {-lz / 2 + m!r}); max ({lx - m!r} {ly / 2 - m!r} {lz / 2 - m!r}); }}
count {N};
length {{ distribution fixed; value {L!r}; }}
diameter {{ distribution fixed; value {D!r}; }}
nSegments {NSEG};
{orient}seed 5;
""")
with open(f"{case}/params", "w") as f:
    f.write(f"{L!r} {D!r} {NSEG} {N} {lx!r} {ly!r} {lz!r}\n")
