#!/usr/bin/python3
"""Set-up of the rotationalCyclic case test.

    setup.py mesh dir      blockMeshDict: the 90 degree sector of the annulus
                           r in [1, 2] mm (arcs), z in [0, 0.5] mm, cyclic
                           side0 (y = 0) <-> side90 (x = 0), rotational about
                           z through 0; walls elsewhere
    setup.py U dir         0/U = Omega x r (Omega = 100 rad/s along z) at the
                           cell centres and on the walls' face centres (read
                           from 0/C, written by postProcess -func
                           writeCellCentres); cyclic on the pair
    setup.py fibers        fiberSeed CSV: fiber 0 (one segment, 0.2 mm, at 40
                           degrees to the radial direction, in plane), fiber 1
                           (four segments, 0.4 mm, 70 degrees to the radial
                           direction in plane, tilted 15 degrees out of it)
"""
import math
import re
import sys

OMEGA = 100.0
WALLS = ("walls",)


def header(cls, loc, obj):
    return ("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
            f"    class {cls};\n    location \"{loc}\";\n    object {obj};\n}}\n")


def mesh(d):
    c = math.sqrt(0.5)
    with open(f"{d}/system/blockMeshDict", "w") as f:
        f.write(header("dictionary", "system", "blockMeshDict"))
        f.write(f"""
scale 0.001;
vertices ((1 0 0) (2 0 0) (0 2 0) (0 1 0)
          (1 0 0.5) (2 0 0.5) (0 2 0.5) (0 1 0.5));
blocks (hex (0 1 2 3 4 5 6 7) (10 30 4) simpleGrading (1 1 1));
edges
(
    arc 1 2 ({2*c!r} {2*c!r} 0) arc 0 3 ({c!r} {c!r} 0)
    arc 5 6 ({2*c!r} {2*c!r} 0.5) arc 4 7 ({c!r} {c!r} 0.5)
);
boundary
(
    side0
    {{
        type cyclic; neighbourPatch side90; transform rotational;
        rotationAxis (0 0 1); rotationCentre (0 0 0); faces ((0 1 5 4));
    }}
    side90
    {{
        type cyclic; neighbourPatch side0; transform rotational;
        rotationAxis (0 0 1); rotationCentre (0 0 0); faces ((3 7 6 2));
    }}
    walls {{ type wall; faces ((1 2 6 5) (0 4 7 3) (0 3 2 1) (4 5 6 7)); }}
);
mergePatchPairs ();
""")


def read_list(text, start):
    """The vectors of the 'N ( (x y z) ... )' list after text[start:]"""
    m = re.compile(r"\s*(\d+)\s*\(").match(text, start)
    n = int(m.group(1))
    vec = re.compile(r"\s*\(([^()]*)\)")
    pos, out = m.end(), []
    for _ in range(n):
        v = vec.match(text, pos)
        out.append(tuple(float(x) for x in v.group(1).split()))
        pos = v.end()
    return out


def omega_x(p):
    return (-OMEGA*p[1], OMEGA*p[0], 0.0)


def fmt(vs):
    return f"{len(vs)}\n(\n" + "".join(f"({u[0]!r} {u[1]!r} {u[2]!r})\n" for u in vs) + ")"


def velocity(d):
    text = open(f"{d}/0/C").read()
    i = text.index("internalField")
    cells = read_list(text, text.index("List<vector>", i) + len("List<vector>"))
    walls = {}
    for w in WALLS:
        j = text.index("value", re.search(rf"\b{w}\s*\{{", text).end())
        walls[w] = read_list(text, text.index("List<vector>", j) + len("List<vector>"))
    with open(f"{d}/0/U", "w") as f:
        f.write(header("volVectorField", "0", "U"))
        f.write("dimensions [0 1 -1 0 0 0 0];\n")
        f.write("internalField nonuniform List<vector>\n"
                + fmt([omega_x(p) for p in cells]) + ";\nboundaryField\n{\n")
        for w, pts in walls.items():
            f.write(f"    {w} {{ type fixedValue; value nonuniform List<vector>\n"
                    + fmt([omega_x(p) for p in pts]) + "; }\n")
        f.write("    side0 { type cyclic; }\n    side90 { type cyclic; }\n}\n")


def fiber(fid, r, theta, z, alpha, tilt, n, length):
    """Hinges of a straight fiber: centre at (r, theta, z), direction at alpha
    to the radial direction in plane, tilted out of plane by tilt"""
    t, a, b = math.radians(theta), math.radians(alpha), math.radians(tilt)
    er = (math.cos(t), math.sin(t))
    et = (-math.sin(t), math.cos(t))
    p = (math.cos(b)*(math.cos(a)*er[0] + math.sin(a)*et[0]),
         math.cos(b)*(math.cos(a)*er[1] + math.sin(a)*et[1]), math.sin(b))
    c = (r*er[0], r*er[1], z)
    for k in range(n + 1):
        s = (k/n - 0.5)*length
        print(f"{fid},{c[0] + s*p[0]!r},{c[1] + s*p[1]!r},{c[2] + s*p[2]!r}")


def fibers():
    print("fiberId,x,y,z")
    fiber(0, 1.5e-3, 20, 0.25e-3, 40, 0, 1, 0.2e-3)
    fiber(1, 1.45e-3, 60, 0.25e-3, 70, 15, 4, 0.4e-3)


if __name__ == "__main__":
    what = sys.argv[1]
    if what == "mesh":
        mesh(sys.argv[2])
    elif what == "U":
        velocity(sys.argv[2])
    else:
        fibers()
