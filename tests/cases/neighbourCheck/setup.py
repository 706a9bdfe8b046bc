#!/usr/bin/python3
"""Neighbour-list check case (issue 11, section 3, "no missed contacts"):
60 nylon fibers as in Folgar's cell (L 6.35 mm, d 0.4 mm, 16 segments,
E 2 GPa), random 3-D at 16 % by volume (packing grow), box
9.9 x 6.8 x 6.8 mm, cyclic in x (flow) AND z (vorticity), walls in y
(gradient, wallPlanes); simple shear 0.5 1/s, eta 12.2 Pa s, beadChain,
AB2, implicit bending, implicit excludedVolume with the given skin,
coulomb mu 0.5, gdot dt = 0.01, to the given strain.
    setup.py <case> <fiberCases dir> <skin: auto or a length> <strain>"""
import math
import sys

case, lib, skin, strain = sys.argv[1:5]
sys.path.insert(0, lib)
from fiberCases import makeCase, write

GDOT, ETA = 0.5, 12.2
L, D, NSEG, E, PHI, N = 6.35e-3, 0.4e-3, 16, 2e9, 0.16, 60
v = N * math.pi * (D / 2) ** 2 * L / PHI
h = (v / (9.9 / 6.8)) ** (1 / 3)
lx, ly, lz = 9.9 / 6.8 * h, h, h
cloud = (f"material {{ rho 1000; E {E!r}; sigmaU 1e12; }}\n"
         "hydrodynamics { model beadChain; }\n"
         f"flowProvider {{ model analytic; analyticCoeffs {{ flow simpleShear;"
         f" shearRate {GDOT!r}; nu {ETA / 1000!r}; }} }}\n"
         "integrator { model adamsBashforth2; }\n"
         "bending { model linearHinge; linearHingeCoeffs { implicit true; } }\n"
         f"contact {{ model excludedVolume; excludedVolumeCoeffs {{"
         f" shearRateRef {GDOT!r}; treatment implicit; skin {skin}; }} }}\n"
         "friction { model coulomb; coulombCoeffs { mu 0.5; } }\n"
         "wall { model wallPlanes; }\n"
         "breakage { model none; }\n")
dt = 0.01 / GDOT
makeCase(case, (0, -ly / 2, -lz / 2), (lx, ly / 2, lz / 2),
         (max(2, int(lx / 2e-3)), max(2, int(ly / 2e-3)), max(2, int(lz / 2e-3))),
         {"left": ("cyclic; neighbourPatch right", ["xmin"]),
          "right": ("cyclic; neighbourPatch left", ["xmax"]),
          "back": ("cyclic; neighbourPatch front", ["zmin"]),
          "front": ("cyclic; neighbourPatch back", ["zmax"]),
          "walls": ("wall", ["ymin", "ymax"])},
         [], D, cloud, endTime=float(strain) / GDOT, deltaT=dt,
         writeInterval=int(round(float(strain) / 0.01)), logInterval=10)
m = 1.05 * D / 2
write(f"{case}/system/fiberSeedDict", "system", "fiberSeedDict", f"""
cloud fiberCloud;
method box;
boxCoeffs {{ min ({m!r} {-ly / 2 + m!r} {-lz / 2 + m!r}); max ({lx - m!r} {ly / 2 - m!r} {lz / 2 - m!r}); }}
count {N};
length {{ distribution fixed; value {L!r}; }}
diameter {{ distribution fixed; value {D!r}; }}
nSegments {NSEG};
orientation {{ type random3D; }}
packing grow;
growCoeffs {{ maxSweeps 40000; logEvery 1000; startScale 0.6; maxGrowth 0.005; }}
seed 5;
""")
