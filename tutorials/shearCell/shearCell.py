#!/usr/bin/python3
"""Writes one shear-cell case (Folgar's Couette experiment as the
dissertation's periodic cell, Ramirez 2014 section 4.3, Table 2):

  - nylon fibers L 6.35 mm, d 0.4 mm (rp 15.9), E 2 GPa (the dissertation
    gives no modulus for them), 16 segments;
  - simple shear u = (gdot y, 0, 0), gdot 0.5 1/s, silicone oil 12.2 Pa s
    (12500 cS); analytic flow provider: the cell's flow is exactly this
    linear field (no mesh interpolation error), and it is periodic in x
    and z as the cell is;
  - the cell [0, Lx] x [-Ly/2, Ly/2] x [0, Lz]: cyclic in x (flow) and z
    (vorticity), walls at y = +-Ly/2 (gradient); Table 2: Ly 15.5 mm and
    Lx = Lz = 62.0, 21.9, 15.5 mm at 1, 8, 16 %, 754 fibers each (the
    fractions count cylinders: 754 capsules fill 1.05, 8.4, 16.8 %);
  - fiberSeed: a periodic box (boxCoeffs/periodic (x z)), random 3-D,
    packing grow (rsa at 1 %);
  - contacts (excludedVolume), Coulomb friction mu 0.5, wallPlanes.

--scale s < 1 shrinks the cell (all three sides) by s at the same
fraction: it holds round(754 s^3) fibers (the tutorial's default and the
case test run small cells).

Usage: shearCell.py CASE --fraction 0.16 [--scale 1] [--strain 100]
       [--gdotDt 5e-4] [--nSegments 16] [--model beadChain] [--seed 1]"""
import argparse
import math
import os

L = 6.35e-3           # fiber length [m]
D = 0.4e-3            # diameter [m]
GDOT = 0.5            # shear rate [1/s]
ETA = 12.2            # silicone oil [Pa s]
RHO = 970.0           # its density [kg/m^3] (only eta = rho nu matters)
E = 2e9               # nylon [Pa]
MU = 0.5              # Coulomb friction
TABLE2 = {0.01: (0.0620, 0.0155, 0.0620), 0.08: (0.0219, 0.0155, 0.0219),
          0.16: (0.0155, 0.0155, 0.0155)}
NFIBERS = 754

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "{loc}";
    object      {obj};
}}
// Written by tutorials/shearCell/shearCell.py
"""


def write(path, loc, obj, body):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER.format(loc=loc, obj=obj) + body + "\n")


def fiberVolume():
    """Capsule volume, as fiberSeed counts it"""
    return math.pi*D*D*L/4 + math.pi*D**3/6


def cell(fraction, scale):
    """(Lx, Ly, Lz) of Table 2 (interpolated at the same Ly for another
    fraction: Lx = Lz from 754 fibers), times scale"""
    if fraction in TABLE2:
        lx, ly, lz = TABLE2[fraction]
    else:
        ly = 0.0155
        lx = lz = math.sqrt(NFIBERS*fiberVolume()/fraction/ly)
    return lx*scale, ly*scale, lz*scale


def blockMesh(lx, ly, lz):
    n = [max(1, round(s/2e-3)) for s in (lx, ly, lz)]
    v = [(0, -ly/2, 0), (lx, -ly/2, 0), (lx, ly/2, 0), (0, ly/2, 0),
         (0, -ly/2, lz), (lx, -ly/2, lz), (lx, ly/2, lz), (0, ly/2, lz)]
    verts = " ".join("(%r %r %r)" % p for p in v)
    return f"""
scale 1;
vertices ({verts});
blocks (hex (0 1 2 3 4 5 6 7) ({n[0]} {n[1]} {n[2]}) simpleGrading (1 1 1));
boundary
(
    bottom {{ type wall; faces ((0 1 5 4)); }}
    top {{ type wall; faces ((3 7 6 2)); }}
    inlet {{ type cyclic; neighbourPatch outlet; faces ((0 4 7 3)); }}
    outlet {{ type cyclic; neighbourPatch inlet; faces ((1 2 6 5)); }}
    back {{ type cyclic; neighbourPatch front; faces ((0 3 2 1)); }}
    front {{ type cyclic; neighbourPatch back; faces ((4 5 6 7)); }}
);
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--fraction", type=float, required=True)
    ap.add_argument("--scale", type=float, default=1.0)
    ap.add_argument("--strain", type=float, default=100.0)
    ap.add_argument("--gdotDt", type=float, default=0.01,
                    help="gdot deltaT (implicit contacts: <= 0.02 at 16 %%, "
                         "docs/core-contact.md; explicit: <= 2.5e-4)")
    ap.add_argument("--contactTreatment", default="implicit",
                    choices=("implicit", "explicit"))
    ap.add_argument("--nSegments", type=int, default=16)
    ap.add_argument("--model", default="beadChain")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--writeStrain", type=float, default=0.5,
                    help="strain between writes")
    ap.add_argument("--orientationStrain", type=float, default=0.1,
                    help="strain between orientation records")
    a = ap.parse_args()

    lx, ly, lz = cell(a.fraction, a.scale)
    dt = a.gdotDt/GDOT
    endTime = a.strain/GDOT
    nSteps = round(endTime/dt)
    writeEvery = max(1, round(a.writeStrain/a.gdotDt))
    orientEvery = max(1, round(a.orientationStrain/a.gdotDt))
    nu = ETA/RHO
    nFibers = max(2, round(NFIBERS*a.scale**3))
    dense = a.fraction > 0.02
    packing = ("packing grow;\ngrowCoeffs { startScale 0.6; maxGrowth 0.005;"
               " logEvery 5000; }" if dense else "packing rsa;")

    c = a.case
    write(f"{c}/system/blockMeshDict", "system", "blockMeshDict",
          blockMesh(lx, ly, lz))
    write(f"{c}/system/controlDict", "system", "controlDict", f"""
application     fiberFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {nSteps*dt!r};   // strain {a.strain} at gdot {GDOT} 1/s
deltaT          {dt!r};   // gdot deltaT = {a.gdotDt}
writeControl    timeStep;
writeInterval   {writeEvery};
purgeWrite      0;
writeFormat     ascii;
writePrecision  15;
writeCompression off;
timeFormat      general;
timePrecision   10;
runTimeModifiable false;
""")
    write(f"{c}/system/fvSchemes", "system", "fvSchemes", """
ddtSchemes { default none; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default none; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(f"{c}/system/fvSolution", "system", "fvSolution", "")
    write(f"{c}/system/fiberSeedDict", "system", "fiberSeedDict", f"""
cloud           fiberCloud;
method          box;
// The whole cell, periodic along the cyclic pairs (x flow, z vorticity)
boxCoeffs       {{ min (0 {-ly/2!r} 0); max ({lx!r} {ly/2!r} {lz!r}); periodic (x z); }}
count           {nFibers};   // 754 (s^3) as the dissertation: {nFibers*fiberVolume()/(lx*ly*lz):.4f} of the cell as capsules
length          {{ distribution fixed; value {L!r}; }}
diameter        {{ distribution fixed; value {D!r}; }}
nSegments       {a.nSegments};
orientation     {{ type random3D; }}
{packing}
seed            {a.seed};
""")
    write(f"{c}/constant/fiberCloudProperties", "constant",
          "fiberCloudProperties", f"""
material
{{
    rho         {RHO!r};     // silicone oil [kg/m^3]: eta = rho nu = {ETA} Pa s
    E           {E!r};     // nylon [Pa]
    sigmaU      1e15;      // no breakage
}}
hydrodynamics {{ model {a.model}; }}
flowProvider
{{
    model       analytic;
    analyticCoeffs {{ flow simpleShear; shearRate {GDOT!r}; nu {nu!r}; }}
}}
integrator {{ model adamsBashforth2; }}
bending {{ model linearHinge; linearHingeCoeffs {{ implicit true; }} }}
contact
{{
    model       excludedVolume;
    excludedVolumeCoeffs {{ shearRateRef {GDOT!r}; treatment {a.contactTreatment}; }}
}}
friction {{ model coulomb; coulombCoeffs {{ mu {MU!r}; }} }}
// The walls at y = +-Ly/2 (the Couette cylinders) slide with the flow,
// u = gdot y: +-gdot Ly/2 (the wall friction and the implicit response act
// on the slip relative to them)
wall
{{
    model wallPlanes;
    wallPlanesCoeffs
    {{
        velocity {{ top ({GDOT*ly/2!r} 0 0); bottom ({-GDOT*ly/2!r} 0 0); }}
    }}
}}
logInterval         {writeEvery};
orientationInterval {orientEvery};
""")
    # fiberFitCI: the whole cell as one control volume (the pathline from
    # the fibers' centroid, y ~ 0, barely moves; radius 1 m takes every
    # fiber at every write), closure-free Folgar-Tucker
    write(f"{c}/system/fiberFitCIDict", "system", "fiberFitCIDict", f"""
closure         closureFree;
CImax           0.1;
deltaT          0.05;   // strain 0.025 per step
minFibers       3;
closureFreeCoeffs {{ replicas 4; seed 1; }}
controlVolumes
{{
    cell {{ type box; min (-1 -1 -1); max (1 1 1); radius 1; stopOnExit false; }}
}}
""")
    print(f"shearCell: fraction {a.fraction}, cell {lx:.5g} x {ly:.5g} x "
          f"{lz:.5g} m, {nFibers} fibers (capsule volume fraction "
          f"{nFibers*fiberVolume()/(lx*ly*lz):.4f}), {nSteps} steps of "
          f"gdot dt {a.gdotDt} to strain {a.strain}")


if __name__ == "__main__":
    main()
