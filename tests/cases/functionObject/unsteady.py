#!/usr/bin/python3
"""The unsteady function-object case: pimpleFoam in a straight channel
x in [0, 12] m (48 x 1 x 1 cells, slip side walls) whose inlet velocity
follows u(t) = U0 + A sin(omega t) (uniformFixedValue sine), outlet at
p = 0. Incompressible, the flow is uniform, U = u(t_n) in every cell at
every solver time t_n whatever deltaT (the pressure gradient takes the
acceleration), except next to the ends: the collocated solver's inlet
(pressure gradient 0 at a fixed-velocity face, which the acceleration
contradicts) and outlet disturb the first and last ~20 cells (measured at
deltaT 0.04, t = 4: 4.5e-2 in the first cell, < 1e-11 in cells 22-35,
x in [5.25, 8.75] m). The rod starts at x = 6 m and travels 1.2 m: its flow
error is below 1e-11 m/s, so the fiber error is the fibers' own. One rigid rod
(one segment, beadChain) tilted in the x-y plane translates with the flow:
x_c(t) = x_c(0) + U0 t + (A/omega)(1 - cos omega t).

usage: unsteady.py <case> <deltaT> [function-object entries...]"""
import math
import os
import sys

U0, A, OMEGA = 0.3, 0.2, math.pi/2
END = 4.0
X0 = (6.0, 0.0, 0.0)        # rod centre
ROD = (0.2, (1.0, 0.5, 0.0))  # length, direction

HEADER = ("FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class {cls};\n"
          "    location \"{loc}\";\n    object {obj};\n}}\n")


def write(case, rel, cls, body):
    path = f"{case}/{rel}"
    os.makedirs(os.path.dirname(path), exist_ok=True)
    loc, obj = os.path.split(rel)
    with open(path, "w") as f:
        f.write(HEADER.format(cls=cls, loc=loc, obj=obj) + body)


def exact(t):
    """Rod centre x(t) in the exact flow"""
    return X0[0] + U0*t + A/OMEGA*(1 - math.cos(OMEGA*t))


def main(case, deltaT, extra):
    write(case, "system/blockMeshDict", "dictionary", """
scale 1;
vertices ((0 -0.25 -0.25) (12 -0.25 -0.25) (12 0.25 -0.25) (0 0.25 -0.25)
          (0 -0.25 0.25) (12 -0.25 0.25) (12 0.25 0.25) (0 0.25 0.25));
blocks (hex (0 1 2 3 4 5 6 7) (48 1 1) simpleGrading (1 1 1));
boundary
(
    inlet { type patch; faces ((0 4 7 3)); }
    outlet { type patch; faces ((1 2 6 5)); }
    sides { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
""")
    write(case, "system/controlDict", "dictionary", f"""
application pimpleFoam;
startFrom startTime;
startTime 0;
stopAt endTime;
endTime {END!r};
deltaT {deltaT};
writeControl runTime;
writeInterval {END!r};
purgeWrite 0;
writeFormat ascii;
writePrecision 17;
writeCompression off;
timeFormat general;
timePrecision 8;
runTimeModifiable false;
functions
{{
    fibers
    {{
        type        fiberCloud;
        libs        ("libfiberCloud.so");
        {" ".join(extra)}
    }}
}}
""")
    write(case, "system/fvSchemes", "dictionary", """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(case, "system/fvSolution", "dictionary", """
solvers
{
    "(p|pFinal)" { solver PCG; preconditioner DIC; tolerance 1e-14; relTol 0; }
    "(U|UFinal)" { solver PBiCGStab; preconditioner DILU; tolerance 1e-14; relTol 0; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0; momentumPredictor yes; }
""")
    write(case, "constant/transportProperties", "dictionary",
          "transportModel Newtonian;\nnu 0.01;\n")
    write(case, "constant/turbulenceProperties", "dictionary", "simulationType laminar;\n")
    write(case, "0/U", "volVectorField", f"""
dimensions [0 1 -1 0 0 0 0];
internalField uniform ({U0!r} 0 0);
boundaryField
{{
    inlet
    {{
        type uniformFixedValue;
        uniformValue sine;
        uniformValueCoeffs
        {{
            frequency {OMEGA/(2*math.pi)!r};
            amplitude {A!r};
            scale (1 0 0);
            level ({U0!r} 0 0);
        }}
        value uniform ({U0!r} 0 0);
    }}
    outlet {{ type zeroGradient; }}
    sides {{ type slip; }}
}}
""")
    write(case, "0/p", "volScalarField", """
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet { type fixedFluxPressure; value uniform 0; }
    outlet { type fixedValue; value uniform 0; }
    sides { type zeroGradient; }
}
""")
    write(case, "constant/fiberCloudProperties", "dictionary", """
material { rho 1; E 1e9; sigmaU 1e9; }
hydrodynamics { model beadChain; }
flowProvider { model live; liveCoeffs { interpolation cellPoint; } }
integrator { model adamsBashforth2; }
bending { model none; }
logInterval 100;
orientationInterval 1;
""")
    write(case, "system/fiberSeedDict", "dictionary", """
cloud fiberCloud;
method csv;
csvCoeffs { file "<constant>/fibers.csv"; diameter 0.01; }
""")
    L, p = ROD
    n = math.sqrt(sum(c*c for c in p))
    p = [c/n for c in p]
    with open(f"{case}/constant/fibers.csv", "w") as f:
        f.write("fiberId,x,y,z\n")
        for s in (-0.5, 0.5):
            f.write("0,%r,%r,%r\n" % tuple(X0[i] + s*L*p[i] for i in range(3)))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
