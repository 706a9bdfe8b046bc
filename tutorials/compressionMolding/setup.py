#!/usr/bin/env python3
"""Write one case of the compressionMolding tutorial (dissertation 4.2).

    setup.py <dir> --stage seed|pre|mold --setting tracer|noContact|contact|friction
             [--preset test|default|full]

SMC bundles (d 0.5 mm, L 25 mm, 16 segments, E 11.7 MPa) in a matrix of
100 Pa s. The mould closes at 1 cm/s from h0 = 9.6 mm (100 % coverage) to
3.2 mm (33 %) in 0.64 s: with dt = 1e-4 s that is the dissertation's
"about 6,400 steps", and 3.2 mm is the 1/8 in plate. A run writes at
t = 0.32, 0.48, 0.64 s: 67, 50, 33 % coverage (h = c h0).

Stages:
  seed  the loose cluster: fiberSeed, in-plane orientation from the
        histogram file, layered (packing lattice) in a gap hPre = h0/fPre*f0
  pre   pre-compression (eq. 39, u = (0, 0, z hdot/h)) with contacts and
        closing walls, hPre -> h0: raises the bundle fraction
  mold  the squeeze flow (eq. 40) with one of the four settings
"""
import argparse
import math
import os
import shutil

D, L, NSEG, E = 0.5e-3, 25e-3, 16, 11.7e6
ETA, RHO = 100.0, 1000.0          # matrix [Pa s], [kg/m^3] (nu = eta/rho)
H0, SPEED = 9.6e-3, 0.01          # gap at 100 % coverage [m], closing [m/s]
T_END = 0.64                      # h = H0/3: 33 % coverage
# The time step, the tutorial's one setting. The dissertation's 1e-4 s stops
# (the guard) with the explicit contact law at 10 % bundle fraction near 50 %
# coverage (contacts stiff under load, issue 11 section 3); 5e-5 s with
# Bev 5 runs through, with Aev on the segment scale eta gdot_ref l^2 (the
# default before the fiber-length scale eta gdot_ref L^2, 16 times larger
# here). The implicit treatment (docs/core-contact.md section 9) runs the
# contact setting at 1e-4 s but the friction setting stops on the guard's
# overlap bound (a jammed pair near 60 % coverage, at 1e-4 and 5e-5 s
# alike): not used yet.
DT = 5e-5
BEV = 5
TREATMENT = "explicit"

# Charge half-sizes a (x, the flow) and b (y, held by the mould), the
# bundle fraction after seeding, the pre-compression and the step
PRESETS = {
    # CTest: 4 segments, one step size larger (see tests/cases/compressionMolding)
    "test":    dict(a=25e-3, b=15e-3, f0=0.10, fPre=0.10, nSeg=4, dt=DT, speedPre=0.05),
    "default": dict(a=25e-3, b=15e-3, f0=0.05, fPre=0.10, nSeg=NSEG, dt=DT, speedPre=0.05),
    # 5,099 bundles (81,584 segments) as in the dissertation, at 25 %:
    # 2 a 2 b h0 0.25 = 5,099 x 4.909e-9 m^3
    "full":    dict(a=65e-3, b=40.65e-3, f0=0.025, fPre=0.25, nSeg=NSEG, dt=DT, speedPre=0.05),
    # Denser, after a real pre-compression, on the small charge: 406
    # bundles of 4 segments, 2.5 % -> 14 % (a factor 5.6 in z; 4.2:
    # 2.5 % -> 25 %), implicit contacts at 1e-4 s in both stages (the
    # dissertation's step). Measured: these stiff 4-segment bundles jam
    # beyond about 14 %: the pre-compression to 20 % stops on the guard at
    # 14.3 % (explicit, 5e-5 s: a segment's speed) and at 15.6 % (implicit
    # at 0.25 m/s: a pair load of 400 N beyond the overlap bound)
    "dense":   dict(a=25e-3, b=15e-3, f0=0.025, fPre=0.14, nSeg=4, dt=1e-4, speedPre=0.05,
                    treatment="implicit"),
}

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  fiberFoam tutorial compressionMolding (written by setup.py)
\\*---------------------------------------------------------------------------*/
FoamFile {{ version 2.0; format ascii; class dictionary; location "{loc}"; object {obj}; }}
"""


def write(case, loc, obj, body):
    os.makedirs(f"{case}/{loc}", exist_ok=True)
    with open(f"{case}/{loc}/{obj}", "w") as f:
        f.write(HEADER.format(loc=loc, obj=obj) + body)


def blockMesh(case, X, Y, h):
    """Box |x| < X, |y| < Y, |z| < h/2; top/bottom: walls (the plates)"""
    nx = max(4, int(2*X/5e-3))
    ny = max(2, int(2*Y/5e-3))
    write(case, "system", "blockMeshDict", f"""
vertices
(
    ({-X} {-Y} {-h/2}) ({X} {-Y} {-h/2}) ({X} {Y} {-h/2}) ({-X} {Y} {-h/2})
    ({-X} {-Y} {h/2}) ({X} {-Y} {h/2}) ({X} {Y} {h/2}) ({-X} {Y} {h/2})
);
blocks ( hex (0 1 2 3 4 5 6 7) ({nx} {ny} 2) simpleGrading (1 1 1) );
boundary
(
    bottom {{ type wall; faces ((0 3 2 1)); }}
    top    {{ type wall; faces ((4 5 6 7)); }}
    sides  {{ type patch; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }}
);
""")
    write(case, "system", "fvSchemes", """
ddtSchemes { default none; } gradSchemes { default Gauss linear; }
divSchemes { default none; } laplacianSchemes { default none; }
interpolationSchemes { default linear; } snGradSchemes { default corrected; }
""")
    write(case, "system", "fvSolution", "\n")


def controlDict(case, t0, t1, dt, nWrite):
    n = int(round((t1 - t0)/dt))
    write(case, "system", "controlDict", f"""
application fiberFoam;
startFrom startTime; startTime {t0}; stopAt endTime; endTime {t1};
deltaT {dt};
writeControl timeStep; writeInterval {max(1, n//nWrite)};
purgeWrite 0; writeFormat ascii; writePrecision 12; writeCompression off;
timeFormat general; timePrecision 8; runTimeModifiable false;
""")


def cloudProperties(case, setting, flow, speed, rateRef, nSeg, treatment=TREATMENT):
    hydro = "passiveTracer" if setting == "tracer" else "beadChain"
    bending = ("none" if setting == "tracer" else
               "linearHinge; linearHingeCoeffs { implicit true; }")
    contact = setting in ("contact", "friction", "pre")
    body = f"""
material {{ rho {RHO}; E {E}; sigmaU 1e12; }}
hydrodynamics {{ model {hydro}; }}
flowProvider
{{
    model analytic;
    analyticCoeffs {{ {flow} nu {ETA/RHO}; }}
}}
integrator {{ model adamsBashforth2; }}
bending {{ model {bending}; }}
breakage {{ model none; }}
logInterval 500;
"""
    if contact:
        body += f"""
contact {{ model excludedVolume; excludedVolumeCoeffs {{ shearRateRef {rateRef}; Bev {BEV}; treatment {treatment}; Aev {ETA*rateRef*(L/nSeg)**2!r}; }} }}
"""
        body += (
            "friction { model coulomb; coulombCoeffs { mu 0.5; } }\n"
            if setting == "friction" else "friction { model none; }\n")
        body += f"""
wall
{{
    model wallPlanes;
    wallPlanesCoeffs
    {{
        patches (top bottom);
        moving {{ patches (top bottom); closingSpeed {speed}; startTime 0; }}
    }}
}}
"""
    else:
        body += "contact { model none; }\nfriction { model none; }\nwall { model none; }\n"
    write(case, "constant", "fiberCloudProperties", body)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--stage", choices=("seed", "pre", "mold"), required=True)
    ap.add_argument("--setting", default="contact",
                    choices=("tracer", "noContact", "contact", "friction"))
    ap.add_argument("--preset", default="default", choices=PRESETS)
    a = ap.parse_args()
    P = PRESETS[a.preset]
    case = a.case
    hPre = H0*P["fPre"]/P["f0"]       # loose-cluster gap
    tPre = (hPre - H0)/P["speedPre"]  # pre-compression time
    margin = L
    if a.stage in ("seed", "pre"):
        blockMesh(case, P["a"] + margin, P["b"] + margin, hPre)
    else:
        blockMesh(case, 3*P["a"] + margin, P["b"] + margin, H0)
    if a.stage == "seed":
        os.makedirs(f"{case}/constant", exist_ok=True)
        here = os.path.dirname(os.path.abspath(__file__))
        shutil.copy(f"{here}/constant/orientation100.dat", f"{case}/constant/")
        write(case, "system", "fiberSeedDict", f"""
cloud fiberCloud;
method box;
boxCoeffs {{ min ({-P['a']} {-P['b']} {-hPre/2}); max ({P['a']} {P['b']} {hPre/2}); }}
volumeFraction {P['f0']};
length {{ distribution fixed; value {L}; }}
diameter {{ distribution fixed; value {D}; }}
nSegments {P['nSeg']};
// In-plane directions from the histogram file (dissertation 4.2: "a program
// was developed to read the experimental histogram ... from a text file")
orientation
{{
    type histogram; normal (0 0 1); direction (1 0 0);
    file "<constant>/orientation100.dat";
}}
packing lattice;
seed 1;
""")
        controlDict(case, 0, 1, 1, 1)
    else:
        # The state of the stage before, as hinges (smc.writeCsv)
        write(case, "system", "fiberSeedDict", f"""
cloud fiberCloud;
method csv;
csvCoeffs {{ file "<constant>/fibers.csv"; diameter {D}; }}
""")
    if a.stage == "pre":
        flow = (f"flow squeeze; precompress true; h0 {hPre}; "
                f"closingSpeed {P['speedPre']}; startTime 0;")
        cloudProperties(case, "pre", flow, P["speedPre"], P["speedPre"]/H0, P["nSeg"],
                        P.get("treatment", TREATMENT))
        controlDict(case, 0, tPre, P["dt"], 1)
    else:
        flow = f"flow squeeze; h0 {H0}; closingSpeed {SPEED}; startTime 0;"
        # shearRateRef: the largest squeeze rate, |hdot|/h at 33 % (3.1 1/s)
        cloudProperties(case, a.setting, flow, SPEED, round(SPEED/(H0/3), 2), P["nSeg"],
                        P.get("treatment", TREATMENT))
        controlDict(case, 0, T_END, P["dt"], 4)


if __name__ == "__main__":
    main()
