#!/usr/bin/python3
"""Set-up of the poiseuilleInterpolation case test.

    setup.py mesh N channelDir     blockMeshDict: x in [0, 2] cyclic (N
                                   cells), y in [-1, 1] walls (N cells),
                                   one cell in z (empty)
    setup.py U N channelDir        0/U = (1 - y^2, 0, 0) at the cell centres
                                   (blockMesh order: x fastest), 0 on walls
    setup.py rods                  fiberSeed CSV: two rods (rp 10, d 0.01,
                                   one segment) along x at y = +-0.5
    setup.py bench                 CSV of 200 fibers (rp 20, 4 segments)
                                   for the speed comparison
"""
import random
import sys


def header(cls, loc, obj):
    return ("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
            f"    class {cls};\n    location \"{loc}\";\n    object {obj};\n}}\n")


def mesh(n, d):
    with open(f"{d}/system/blockMeshDict", "w") as f:
        f.write(header("dictionary", "system", "blockMeshDict"))
        f.write(f"""
scale 1;
vertices ((0 -1 -0.05) (2 -1 -0.05) (2 1 -0.05) (0 1 -0.05)
          (0 -1 0.05) (2 -1 0.05) (2 1 0.05) (0 1 0.05));
blocks (hex (0 1 2 3 4 5 6 7) ({n} {n} 1) simpleGrading (1 1 1));
edges ();
boundary
(
    top {{ type wall; faces ((3 7 6 2)); }}
    bottom {{ type wall; faces ((1 5 4 0)); }}
    left {{ type cyclic; neighbourPatch right; faces ((0 4 7 3)); }}
    right {{ type cyclic; neighbourPatch left; faces ((2 6 5 1)); }}
    frontAndBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
mergePatchPairs ();
""")


def velocity(n, d):
    h = 2.0/n
    with open(f"{d}/0/U", "w") as f:
        f.write(header("volVectorField", "0", "U"))
        f.write("dimensions [0 1 -1 0 0 0 0];\n")
        f.write(f"internalField nonuniform List<vector>\n{n*n}\n(\n")
        for j in range(n):
            y = -1 + (j + 0.5)*h
            u = repr(1 - y*y)
            for _ in range(n):
                f.write(f"({u} 0 0)\n")
        f.write(");\nboundaryField\n{\n"
                "    top { type fixedValue; value uniform (0 0 0); }\n"
                "    bottom { type fixedValue; value uniform (0 0 0); }\n"
                "    left { type cyclic; }\n    right { type cyclic; }\n"
                "    frontAndBack { type empty; }\n}\n")


def rods():
    print("fiberId,x,y,z")
    for i, y in enumerate((0.5, -0.5)):
        xc = 0.5 + i
        print(f"{i},{xc - 0.05!r},{y},0\n{i},{xc + 0.05!r},{y},0")


def bench():
    rng = random.Random(1)
    print("fiberId,x,y,z")
    for i in range(200):
        xc, yc = rng.uniform(0.3, 1.7), rng.uniform(-0.7, 0.7)
        for k in range(5):
            print(f"{i},{xc - 0.1 + 0.05*k!r},{yc!r},0")


if __name__ == "__main__":
    what = sys.argv[1]
    if what == "mesh":
        mesh(int(sys.argv[2]), sys.argv[3])
    elif what == "U":
        velocity(int(sys.argv[2]), sys.argv[3])
    elif what == "rods":
        rods()
    else:
        bench()
