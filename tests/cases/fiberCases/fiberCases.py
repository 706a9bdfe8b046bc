#!/usr/bin/python3
"""Writes the small fiberFoam cases of the case tests (breakage, contactOverlap,
restart, twoD, wall, outlet, parallelMessage): a blockMesh box, fibers as a CSV
of hinges for fiberSeed, an analytic flow and the cloud's sub-models.
Also reads a written time's Lagrangian fields (ASCII) for the checks."""
import os
import re

import numpy as np

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "{loc}";
    object      {obj};
}}
"""

FACES = {"xmin": "(0 4 7 3)", "xmax": "(1 2 6 5)", "ymin": "(0 1 5 4)",
         "ymax": "(3 7 6 2)", "zmin": "(0 3 2 1)", "zmax": "(4 5 6 7)"}


def write(path, loc, obj, body):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER.format(loc=loc, obj=obj) + body + "\n")


def makeCase(case, lo, hi, cells, patches, fibers, diameter, cloud,
             endTime, deltaT, writeInterval, writeFormat="ascii", logInterval=10):
    """patches: {name: (type, [faces])}; fibers: list of hinge arrays (N+1, 3);
    cloud: the body of constant/fiberCloudProperties"""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    verts = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
             (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    bnd = "".join(f"    {n} {{ type {t}; faces ({' '.join(FACES[f] for f in fs)}); }}\n"
                  for n, (t, fs) in patches.items())
    write(f"{case}/system/blockMeshDict", "system", "blockMeshDict",
          "scale 1;\nvertices (" + " ".join("(%r %r %r)" % v for v in verts) + ");\n"
          f"blocks (hex (0 1 2 3 4 5 6 7) ({cells[0]} {cells[1]} {cells[2]}) simpleGrading (1 1 1));\n"
          f"boundary\n(\n{bnd});\n")
    write(f"{case}/system/controlDict", "system", "controlDict", f"""
application fiberFoam;
startFrom startTime;
startTime 0;
stopAt endTime;
endTime {endTime!r};
deltaT {deltaT!r};
writeControl timeStep;
writeInterval {writeInterval};
purgeWrite 0;
writeFormat {writeFormat};
writePrecision 17;
writeCompression off;
timeFormat general;
timePrecision 8;
runTimeModifiable false;
""")
    write(f"{case}/system/fvSchemes", "system", "fvSchemes", """
ddtSchemes { default none; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default none; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(f"{case}/system/fvSolution", "system", "fvSolution", "")
    write(f"{case}/system/fiberSeedDict", "system", "fiberSeedDict", f"""
cloud fiberCloud;
method csv;
csvCoeffs {{ file "<constant>/fibers.csv"; diameter {diameter!r}; }}
""")
    write(f"{case}/constant/fiberCloudProperties", "constant", "fiberCloudProperties",
          cloud + f"\nlogInterval {logInterval};\n")
    with open(f"{case}/constant/fibers.csv", "w") as f:
        f.write("fiberId,x,y,z\n")
        for i, h in enumerate(fibers):
            for x in h:
                f.write("%d,%r,%r,%r\n" % (i, *map(float, x)))


def straight(x0, p, L, n):
    p = np.asarray(p, float) / np.linalg.norm(p)
    return np.array([np.asarray(x0, float) + p * L * k / n for k in range(n + 1)])


def cloudDict(flow, material="rho 1; E 1e9; sigmaU 1e9;", hydro="beadChain",
              bending="linearHinge", contact="none", friction="none",
              wall="none", breakage="none", integrator="adamsBashforth2"):
    def concern(name, model):
        if " " in model:  # model name + coefficients
            m, coeffs = model.split(" ", 1)
            return f"{name} {{ model {m}; {m}Coeffs {{ {coeffs} }} }}\n"
        return f"{name} {{ model {model}; }}\n"
    return (f"material {{ {material} }}\n"
            + concern("hydrodynamics", hydro)
            + f"flowProvider {{ model analytic; analyticCoeffs {{ {flow} }} }}\n"
            + concern("integrator", integrator) + concern("bending", bending)
            + concern("contact", contact) + concern("friction", friction)
            + concern("wall", wall) + concern("breakage", breakage))


def times(case):
    """Time directories with a cloud, sorted by value"""
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(f"{case}/{d}/lagrangian/fiberCloud"):
            out.append((t, d))
    return [d for t, d in sorted(out)]


def readField(path):
    """An ASCII IOField<label|scalar|vector> as a numpy array"""
    with open(path) as f:
        text = f.read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    m = re.search(r"(\d+)\s*([({])", body)
    n = int(m.group(1))
    if m.group(2) == "{":  # uniform short form  N{value}
        inner = body[m.end():body.index("}", m.end())]
        vals = [float(v) for v in inner.replace("(", " ").replace(")", " ").split()]
        a = np.tile(vals, (n, 1))
        return a[:, 0] if len(vals) == 1 else a
    inner = body[m.end():body.rindex(")")]
    nums = [float(v) for v in inner.replace("(", " ").replace(")", " ").split()]
    a = np.array(nums)
    return a.reshape(n, -1).squeeze(axis=1) if a.size == n else a.reshape(n, -1)


def readCloud(case, time):
    d = f"{case}/{time}/lagrangian/fiberCloud"
    names = ["fiberId", "segmentIndex", "direction", "length", "diameter",
             "startHinge", "status", "hingeAngle", "family"]
    return {n: readField(f"{d}/{n}") for n in names if os.path.exists(f"{d}/{n}")}


def segDist(x0, p0, l0, x1, p1, l1):
    """Closest distance of two segment axes (clamped, Ericson 5.1.9)"""
    d1, d2 = p0 * l0, p1 * l1
    r = x0 - x1
    a, e, f = d1 @ d1, d2 @ d2, d2 @ r
    c, b = d1 @ r, d1 @ d2
    den = a * e - b * b
    s = np.clip((b * f - c * e) / den, 0, 1) if den > 1e-14 * a * e else 0.0
    t = (b * s + f) / e
    if t < 0:
        t, s = 0.0, np.clip(-c / a, 0, 1)
    elif t > 1:
        t, s = 1.0, np.clip((b - c) / a, 0, 1)
    return np.linalg.norm(x0 + d1 * s - x1 - d2 * t)
