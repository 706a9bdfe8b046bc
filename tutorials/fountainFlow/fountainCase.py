#!/usr/bin/python3
# fiberFoam: fiber-segment simulation in OpenFOAM flows
# License: GPL-3.0-or-later
"""Write the interFoam slit-and-piston fountain-flow case in the piston's
frame (README.md): the piston a no-slip wall at x = 0, the mold walls
y = +-H/2 moving at -V, polymer from the piston to the initial front
x = xFront, air beyond, the open end x = Lx (totalPressure, inletOutlet),
a cyclic front/back pair (a slab of thickness Lz, the fibers in 3-D).

    fountainCase.py case DIR SIZE     SIZE: test | default | full
    fountainCase.py fibers DIR SIZE PROVIDER [contacts]
                                      PROVIDER: live | series:FLOWCASE

case writes DIR/{0,constant,system}; blockMesh and setFields make the mesh
and the initial alpha.polymer. fibers writes the fiber cloud's
constant/fiberCloudProperties and system/fiberSeedDict into DIR (the flow
case for live, where the function object is added to system/controlDict;
a fiber case for fiberFoam with flowProvider timeSeries on FLOWCASE).
All lengths in m, times in s (SI)."""
import os
import sys

H = 2e-3            # slit gap [m]
V = 0.05            # piston speed [m/s]
RHO_P = 750.0       # polyethylene melt density [kg/m^3]
ETA0 = 1000.0       # zero-shear viscosity [Pa s]
ETAINF = 1.0        # infinite-shear viscosity [Pa s]
K = 0.1             # Carreau time constant [s]
NC = 0.4            # Carreau index
RHO_A = 1.0         # air [kg/m^3]
NU_A = 1.48e-5      # air [m^2/s]
SIGMA = 0.03        # surface tension PE melt / air [N/m]
THETA = 90          # static contact angle [deg]

# Carbon fibers (Table 3: d 7 um, mean L 0.5 mm, 5 % in the initial
# cluster; E and sigmaU of a standard-modulus PAN fiber, T300 class)
FIBER_D = 7e-6
FIBER_LMIN, FIBER_LMAX = 4e-4, 6e-4   # our choice: uniform lengths, mean 0.5 mm
FIBER_SEG = 1e-4        # segment length: 5 segments of l/d 14
FIBER_E = 230e9
FIBER_SIGMAU = 3.53e9
# cluster (fractions of H; x from the piston, y from the centre line) and
# its fibers: count or volume fraction
CLUSTERS = {
    "test":    dict(x=(1.1, 1.6), y=(-0.25, 0.25), count=30),
    "default": dict(x=(1.7, 1.875), y=(-1/6, 1/6), fraction=0.05),
    "full":    dict(x=(1.0, 2.0), y=(-1/6, 1/6), fraction=0.05),
}

# size: cells across the gap, slit length / H, front at / H, end time, deltaT,
# write interval
SIZES = {
    "test":    dict(ny=12, lx=2.5, xf=1.75, lz=0.8e-3, endTime=0.02,
                    deltaT=4e-5, write=1e-3),
    "default": dict(ny=12, lx=3.0, xf=2.0, lz=0.8e-3, endTime=0.12,
                    deltaT=4e-5, write=2e-3),
    "full":    dict(ny=24, lx=4.0, xf=2.5, lz=0.8e-3, endTime=0.3,
                    deltaT=1.25e-5, write=2e-3),
}

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
"""


def write(path, cls, obj, body):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    loc = os.path.basename(os.path.dirname(path))
    with open(path, "w") as f:
        f.write(HEADER.format(cls=cls, loc=loc, obj=obj) + body)


def block_mesh(d, s):
    ny = s["ny"]
    dx = H/ny
    lx = s["lx"]*H
    nx = int(round(lx/dx))
    lz = s["lz"]
    y0, y1 = -H/2, H/2
    body = f"""
convertToMeters 1;
vertices
(
    (0 {y0} 0) ({lx} {y0} 0) ({lx} {y1} 0) (0 {y1} 0)
    (0 {y0} {lz}) ({lx} {y0} {lz}) ({lx} {y1} {lz}) (0 {y1} {lz})
);
blocks ( hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1) );
edges ();
boundary
(
    piston {{ type wall; faces ( (0 4 7 3) ); }}
    walls {{ type wall; faces ( (0 1 5 4) (3 7 6 2) ); }}
    open {{ type patch; faces ( (1 2 6 5) ); }}
    back {{ type cyclic; neighbourPatch front; faces ( (0 3 2 1) ); }}
    front {{ type cyclic; neighbourPatch back; faces ( (4 5 6 7) ); }}
);
mergePatchPairs ();
"""
    write(os.path.join(d, "system/blockMeshDict"), "dictionary",
          "blockMeshDict", body)
    return nx, ny


def fields(d):
    cyc = "    \"(front|back)\" { type cyclic; }\n"
    write(os.path.join(d, "0/U"), "volVectorField", "U", f"""
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{{
    piston {{ type noSlip; }}
    walls {{ type fixedValue; value uniform (-{V} 0 0); }}
    open {{ type pressureInletOutletVelocity; value uniform (0 0 0); }}
{cyc}}}
""")
    write(os.path.join(d, "0/p_rgh"), "volScalarField", "p_rgh", f"""
dimensions [1 -1 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{{
    "(piston|walls)" {{ type fixedFluxPressure; value uniform 0; }}
    open {{ type totalPressure; p0 uniform 0; value uniform 0; }}
{cyc}}}
""")
    write(os.path.join(d, "0/alpha.polymer.orig"), "volScalarField",
          "alpha.polymer", f"""
dimensions [0 0 0 0 0 0 0];
internalField uniform 0;
boundaryField
{{
    piston {{ type zeroGradient; }}
    walls {{ type constantAlphaContactAngle; theta0 {THETA}; limit gradient;
             value uniform 0; }}
    open {{ type inletOutlet; inletValue uniform 0; value uniform 0; }}
{cyc}}}
""")


def constant(d):
    nu0, nuInf = ETA0/RHO_P, ETAINF/RHO_P
    write(os.path.join(d, "constant/transportProperties"), "dictionary",
          "transportProperties", f"""
phases (polymer air);
polymer
{{
    transportModel  BirdCarreau;
    BirdCarreauCoeffs
    {{
        nu0     {nu0:.10g};     // eta0 {ETA0} Pa s / rho
        nuInf   {nuInf:.10g};   // etaInf {ETAINF} Pa s / rho
        k       {K};
        n       {NC};
    }}
    rho             {RHO_P};
}}
air
{{
    transportModel  Newtonian;
    nu              {NU_A};
    rho             {RHO_A};
}}
sigma           {SIGMA};
""")
    write(os.path.join(d, "constant/g"), "uniformDimensionedVectorField",
          "g", "\ndimensions [0 1 -2 0 0 0 0];\nvalue (0 0 0);\n")
    write(os.path.join(d, "constant/turbulenceProperties"), "dictionary",
          "turbulenceProperties", "\nsimulationType laminar;\n")


def system(d, s):
    xf = s["xf"]*H
    write(os.path.join(d, "system/setFieldsDict"), "dictionary",
          "setFieldsDict", f"""
defaultFieldValues ( volScalarFieldValue alpha.polymer 0 );
regions
(
    boxToCell
    {{
        box (-1 -1 -1) ({xf} 1 1);
        fieldValues ( volScalarFieldValue alpha.polymer 1 );
    }}
);
""")
    write(os.path.join(d, "system/controlDict"), "dictionary",
          "controlDict", f"""
application     interFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {s['endTime']};
deltaT          {s['deltaT']};
writeControl    runTime;
writeInterval   {s['write']};
purgeWrite      0;
writeFormat     ascii;
writePrecision  17;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable no;
adjustTimeStep  no;
maxCo           0.5;
maxAlphaCo      0.5;
maxDeltaT       1;
""")
    write(os.path.join(d, "system/fvSchemes"), "dictionary", "fvSchemes", """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    div(rhoPhi,U)  Gauss linearUpwind grad(U);
    div(phi,alpha)  Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(os.path.join(d, "system/fvSolution"), "dictionary", "fvSolution", """
solvers
{
    "alpha.polymer.*"
    {
        nAlphaCorr      2;
        nAlphaSubCycles 1;
        cAlpha          1;
        MULESCorr       yes;
        nLimiterIter    5;
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-8;
        relTol          0;
    }
    "pcorr.*" { solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0; }
    p_rgh { solver PCG; preconditioner DIC; tolerance 1e-9; relTol 0.01; }
    p_rghFinal { $p_rgh; relTol 0; }
    "(U|UFinal)" { solver PBiCGStab; preconditioner DILU; tolerance 1e-10; relTol 0; }
}
PIMPLE
{
    momentumPredictor   no;     // yes diverges in the first steps (the explicit dev2(T(grad(U))) of eta 1e3 Pa s)
    nOuterCorrectors    1;
    nCorrectors         3;
    nNonOrthogonalCorrectors 0;
}
relaxationFactors { equations { ".*" 1; } }
""")


def fibers(d, size, provider, contacts):
    s, c = SIZES[size], CLUSTERS[size]
    if provider == "live":
        flow = "model live; liveCoeffs { interpolation cellPoint; }"
    elif provider.startswith("series:"):
        flow = ("model timeSeries; timeSeriesCoeffs { case \"%s\";"
                " interpolation cellPoint; }" % provider[7:])
    else:
        sys.exit("fibers: PROVIDER is live or series:FLOWCASE")
    contact = ""
    if contacts:
        # A_ev = eta gdot_ref l^2 with gdot_ref = 2V/H, the shear rate of
        # the polymer's core where the cluster interacts (README.md); the
        # fiber step is half the solver's (the guard's contact rule
        # gdot_ref l dt < a/B_ev at a third of its limit: at the solver's
        # step, 0.7 of it, the jammed cluster at the front blew up); skin
        # 1e-5 m, ten end displacements per step
        contact = """
contact
{
    model       excludedVolume;
    excludedVolumeCoeffs { shearRateRef %g; skin 1e-5; }
}
wall            { model wallPatches; }
""" % (2*V/H)
    write(os.path.join(d, "constant/fiberCloudProperties"), "dictionary",
          "fiberCloudProperties", f"""
// Carbon fibers in the polymer of the interFoam fountain flow (README.md)
material
{{
    rho         {RHO_P};         // unused: the flow's mixture mu
    E           {FIBER_E:g};         // carbon fiber [Pa]
    sigmaU      {FIBER_SIGMAU:g};        // carbon fiber [Pa]
}}
hydrodynamics   {{ model slenderBody; slenderBodyCoeffs {{ nGauss 2; }} }}
flowProvider    {{ {flow} }}
integrator      {{ model adamsBashforth2; }}
bending         {{ model linearHinge; linearHingeCoeffs {{ implicit true; }} }}
{contact}
freeSurface     {{ model alphaProjection; }}
logInterval     100;
orientationInterval 0;
""")
    lz = s["lz"]
    target = (f"count {c['count']};" if "count" in c
              else f"volumeFraction {c['fraction']};")
    write(os.path.join(d, "system/fiberSeedDict"), "dictionary",
          "fiberSeedDict", f"""
cloud       fiberCloud;
method      box;
boxCoeffs   {{ min ({c['x'][0]*H:g} {c['y'][0]*H:g} 0); max ({c['x'][1]*H:g} {c['y'][1]*H:g} {lz:g}); }}
{target}
length      {{ distribution uniform; min {FIBER_LMIN:g}; max {FIBER_LMAX:g}; }}
diameter    {{ distribution fixed; value {FIBER_D:g}; }}
segmentLength {FIBER_SEG:g};
orientation {{ type random3D; }}
packing     rsa;
seed        1;
""")
    nSub = 2 if contacts else 1
    if provider == "live":
        with open(os.path.join(d, "system/controlDict"), "a") as f:
            f.write("""
functions
{
    fibers
    {
        type        fiberCloud;
        libs        ("libfiberCloud.so");
        nSubCycles  %d;
    }
}
""" % nSub)
    else:
        write(os.path.join(d, "system/controlDict"), "dictionary",
              "controlDict", f"""
application     fiberFoam;
// alpha.polymer of the flow case has constantAlphaContactAngle walls
libs            ("libtwoPhaseProperties.so");
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {s['endTime']};
deltaT          {s['deltaT']/nSub:.10g};
writeControl    runTime;
writeInterval   {s['write']};
purgeWrite      0;
writeFormat     ascii;
writePrecision  17;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable no;
""")


def main():
    a = sys.argv[1:]
    if len(a) == 3 and a[0] == "case" and a[2] in SIZES:
        d, s = a[1], SIZES[a[2]]
        nx, ny = block_mesh(d, s)
        fields(d)
        constant(d)
        system(d, s)
        print(f"fountainCase: {d}: {nx} x {ny} x 1 cells, H {H} m, V {V}"
              f" m/s, front at x = {s['xf']*H} m, endTime {s['endTime']} s,"
              f" deltaT {s['deltaT']} s")
    elif len(a) in (4, 5) and a[0] == "fibers" and a[2] in SIZES \
            and (len(a) == 4 or a[4] == "contacts"):
        fibers(a[1], a[2], a[3], len(a) == 5)
    else:
        sys.exit("usage: fountainCase.py case DIR test|default|full\n"
                 "       fountainCase.py fibers DIR test|default|full"
                 " live|series:FLOWCASE [contacts]")


if __name__ == "__main__":
    main()
