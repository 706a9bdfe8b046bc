#!/usr/bin/python3
"""Folgar's shear cell at 16 % (issue 11, section 3), for the dense-contact
benchmark: 754 nylon fibers, L 6.35 mm, d 0.4 mm (rp 15.9), 16 segments,
E 2 GPa, random 3-D, seeded by fiberSeed's packing grow in a box
20 x 13.7 x 13.7 mm (16.0 % by volume), periodic (cyclic) in x (flow),
walls in y (gradient) and z (vorticity); simple shear 0.5 1/s in silicone
oil of 12.2 Pa s (rho 1000, nu 0.0122); beadChain, AB2, implicit bending,
excludedVolume defaults, coulomb mu 0.5, wallPlanes.

    setup.py seed <case> <tests/cases/fiberCases dir> [nFibers]
    setup.py run <case> <treatment> <gdot dt> <strain> [skin]
nFibers scales the box at the same fraction (default 754). A skin (a
length or auto) is written into the contact coefficients, with the
per-phase profile on (the neighbour-list runs)."""
import os
import sys

L, D, NSEG, GDOT, ETA = 6.35e-3, 0.4e-3, 16, 0.5, 12.2
PHI = 0.16


def box(n):
    """Box lengths at the fraction PHI for n fibers: x 20/13.7 of y = z"""
    v = n * 3.141592653589793 * (D / 2) ** 2 * L / PHI
    r = 20.0 / 13.7
    h = (v / r) ** (1 / 3)
    return r * h, h, h


def seed(case, lib, n):
    sys.path.insert(0, lib)
    from fiberCases import makeCase, write
    lx, ly, lz = box(n)
    # (fiberCases writes "type <type>;": the cyclic pair's neighbour rides
    # along)
    makeCase(case, (0, -ly / 2, -lz / 2), (lx, ly / 2, lz / 2),
             (max(2, int(lx / 2e-3)), max(2, int(ly / 2e-3)), max(2, int(lz / 2e-3))),
             {"left": ("cyclic; neighbourPatch right", ["xmin"]),
              "right": ("cyclic; neighbourPatch left", ["xmax"]),
              "walls": ("wall", ["ymin", "ymax", "zmin", "zmax"])},
             [], D, cloud("implicit"), endTime=1.0, deltaT=1e-3,
             writeInterval=100000)
    # Fibers kept a radius inside the walls, anywhere along x (they do not
    # cross the cyclic faces at the start: no periodic seeding needed)
    m = 1.05 * D / 2
    write(f"{case}/system/fiberSeedDict", "system", "fiberSeedDict", f"""
cloud fiberCloud;
method box;
boxCoeffs {{ min ({m!r} {-ly / 2 + m!r} {-lz / 2 + m!r}); max ({lx - m!r} {ly / 2 - m!r} {lz / 2 - m!r}); }}
count {n};
length {{ distribution fixed; value {L!r}; }}
diameter {{ distribution fixed; value {D!r}; }}
nSegments {NSEG};
orientation {{ type random3D; }}
packing grow;
growCoeffs {{ maxSweeps 40000; logEvery 500; startScale 0.6; maxGrowth 0.005; }}
seed 11;
""")


def cloud(treatment, skin=None):
    extra = f" skin {skin};" if skin else ""
    return (f"material {{ rho 1000; E 2e9; sigmaU 1e12; }}\n"
            f"hydrodynamics {{ model beadChain; }}\n"
            f"flowProvider {{ model analytic; analyticCoeffs {{ flow simpleShear;"
            f" shearRate {GDOT!r}; nu {ETA / 1000!r}; }} }}\n"
            "integrator { model adamsBashforth2; }\n"
            "bending { model linearHinge; linearHingeCoeffs { implicit true; } }\n"
            f"contact {{ model excludedVolume; excludedVolumeCoeffs {{"
            f" shearRateRef {GDOT!r}; treatment {treatment};{extra} }} }}\n"
            "friction { model coulomb; coulombCoeffs { mu 0.5; } }\n"
            "wall { model wallPlanes; }\n"
            "breakage { model none; }\n"
            # The benchmark measures the stability itself: the guard warns
            # instead of stopping (its start-up check refuses explicit
            # steps above the rule, which the scan must run)
            "guard { stop false; }\n")


def run(case, treatment, gdt, strain, skin=None):
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..",
                                    "tests", "cases", "fiberCases"))
    from fiberCases import write
    dt = gdt / GDOT
    end = strain / GDOT
    nSteps = int(round(end / dt))
    write(f"{case}/constant/fiberCloudProperties", "constant",
          "fiberCloudProperties",
          cloud(treatment, skin) + f"\nlogInterval {max(1, nSteps // 20)};\n"
          + ("profile true;\n" if skin else ""))
    ctl = open(f"{case}/system/controlDict").read()
    import re
    ctl = re.sub(r"endTime [^;]*;", f"endTime {end!r};", ctl)
    ctl = re.sub(r"deltaT [^;]*;", f"deltaT {dt!r};", ctl)
    ctl = re.sub(r"writeInterval [^;]*;", f"writeInterval {nSteps};", ctl)
    open(f"{case}/system/controlDict", "w").write(ctl)


if __name__ == "__main__":
    if sys.argv[1] == "seed":
        seed(sys.argv[2], sys.argv[3], int(sys.argv[4]) if len(sys.argv) > 4 else 754)
    else:
        run(sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]),
            sys.argv[6] if len(sys.argv) > 6 else None)
