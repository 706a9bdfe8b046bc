#!/usr/bin/python3
"""Set-up of the fiberFoam step-rate benchmark (benchmarks/cases/stepRate).

    setup.py flow DIR NX NY NZ     the flow case: a periodic unit cube of
                                   NX x NY x NZ cells (cyclic on all three
                                   pairs), 0/U the 3-D periodic,
                                   divergence-free field
                                       u = U0 (sin 2 pi y, sin 2 pi z, sin 2 pi x)
                                   at the cell centres (each component
                                   independent of its own coordinate), a
                                   Bird-Carreau viscosity (eta varies with
                                   the local shear rate)
    setup.py fibers DIR MODE HYDRO NFIBERS NSTEPS
                                   the fiber case: fiberSeedDict (NFIBERS
                                   fibers of 4 segments, L 0.04, d 0.002,
                                   random 3-D, in the whole box) and
                                   fiberCloudProperties with interpolation
                                   MODE and hydrodynamics HYDRO, profile on;
                                   NSTEPS steps of deltaT
The cell size is 0.02 m in x and y (NX = NY = 50) and 0.025 m in z
(NZ = 40): 1e5 cells. U0 = 0.1 m/s and deltaT = 0.04 s move a fiber about
0.2 cells per step; the strain per step is 2 pi U0 deltaT = 0.025.
"""
import math
import sys

U0 = 0.1
DT = 0.04


def header(cls, loc, obj):
    return ("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
            f"    class {cls};\n    location \"{loc}\";\n    object {obj};\n}}\n")


def write(path, cls, loc, obj, body):
    with open(path, "w") as f:
        f.write(header(cls, loc, obj))
        f.write(body)


FV_SCHEMES = """
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""


def control(d, app, end, dt):
    write(f"{d}/system/controlDict", "dictionary", "system", "controlDict", f"""
application     {app};
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {end!r};
deltaT          {dt!r};
writeControl    timeStep;
writeInterval   100000;
writeFormat     binary;
writePrecision  12;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
""")
    write(f"{d}/system/fvSchemes", "dictionary", "system", "fvSchemes", FV_SCHEMES)
    write(f"{d}/system/fvSolution", "dictionary", "system", "fvSolution", "\n")


def flow(d, nx, ny, nz):
    control(d, "none", 0, 1)
    write(f"{d}/system/blockMeshDict", "dictionary", "system", "blockMeshDict", f"""
scale 1;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) ({nx} {ny} {nz}) simpleGrading (1 1 1));
edges ();
boundary
(
    x0 {{ type cyclic; neighbourPatch x1; faces ((0 4 7 3)); }}
    x1 {{ type cyclic; neighbourPatch x0; faces ((1 2 6 5)); }}
    y0 {{ type cyclic; neighbourPatch y1; faces ((0 1 5 4)); }}
    y1 {{ type cyclic; neighbourPatch y0; faces ((3 7 6 2)); }}
    z0 {{ type cyclic; neighbourPatch z1; faces ((0 3 2 1)); }}
    z1 {{ type cyclic; neighbourPatch z0; faces ((4 5 6 7)); }}
);
mergePatchPairs ();
""")
    write(f"{d}/constant/transportProperties", "dictionary", "constant",
          "transportProperties", """
transportModel  BirdCarreau;
BirdCarreauCoeffs
{
    nu0     [0 2 -1 0 0 0 0] 1;     // eta0 = rho nu0 = 1000 Pa s
    nuInf   [0 2 -1 0 0 0 0] 0.01;
    k       [0 0 1 0 0 0 0] 5;      // k gdot ~ 1 at the largest shear rates
    n       [0 0 0 0 0 0 0] 0.4;
}
""")
    rows = []
    for k in range(nz):
        z = (k + 0.5)/nz
        for j in range(ny):
            y = (j + 0.5)/ny
            sy, sz = U0*math.sin(2*math.pi*y), U0*math.sin(2*math.pi*z)
            for i in range(nx):
                x = (i + 0.5)/nx
                rows.append(f"({sy!r} {sz!r} {U0*math.sin(2*math.pi*x)!r})")
    patches = "".join(f"    {p} {{ type cyclic; }}\n"
                      for p in ("x0", "x1", "y0", "y1", "z0", "z1"))
    write(f"{d}/0/U", "volVectorField", "0", "U",
          "dimensions [0 1 -1 0 0 0 0];\n"
          f"internalField nonuniform List<vector>\n{len(rows)}\n(\n"
          + "\n".join(rows) + "\n);\nboundaryField\n{\n" + patches + "}\n")


def fibers(d, mode, hydro, nfibers, nsteps):
    control(d, "fiberFoam", nsteps*DT, DT)
    write(f"{d}/system/fiberSeedDict", "dictionary", "system", "fiberSeedDict", f"""
cloud           fiberCloud;
method          box;
boxCoeffs       {{ min (0.03 0.03 0.03); max (0.97 0.97 0.97); }}
count           {nfibers};
length          {{ distribution fixed; value 0.04; }}
diameter        {{ distribution fixed; value 0.002; }}
nSegments       4;
orientation     {{ type random3D; }}
packing         rsa;
seed            7;
""")
    write(f"{d}/constant/fiberCloudProperties", "dictionary", "constant",
          "fiberCloudProperties", f"""
material {{ rho 1000; E 1e9; sigmaU 1e15; }}
hydrodynamics {{ model {hydro}; slenderBodyCoeffs {{ nGauss 2; }} }}
flowProvider
{{
    model       frozen;
    frozenCoeffs
    {{
        case            "../flow";
        time            latestTime;
        interpolation   {mode};
    }}
}}
integrator {{ model adamsBashforth2; }}
bending {{ model linearHinge; linearHingeCoeffs {{ implicit true; }} }}
logInterval         {nsteps};
orientationInterval 0;
profile             true;
""")


if __name__ == "__main__":
    what = sys.argv[1]
    if what == "flow":
        flow(sys.argv[2], *map(int, sys.argv[3:6]))
    elif what == "fibers":
        fibers(sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5]),
               int(sys.argv[6]))
    else:
        sys.exit(f"setup.py: unknown {what}")
