#!/usr/bin/python3
"""Flow cases for the badInput suite (run blockMesh in them afterwards).

  setup.py flow <dir> [--box x0 x1 y0 y1 z0 z1] [--cells nx ny nz]
                      [--U ux uy uz] [--times t ...] [--format ascii|binary]
                      [--nan t:cell] [--pimple]

writes a complete case: system/{controlDict,fvSchemes,fvSolution,
blockMeshDict}, constant/transportProperties and <t>/U for each time, U a
nonuniform list (so that a binary file holds raw doubles) of the uniform
value --U, with a NaN in cell <cell> of time <t> for --nan (only binary
files can hold a NaN: OpenFOAM's ASCII reader does not parse "nan"). One
patch "walls" (type wall) around the box, U fixedValue --U on it. --pimple
adds what pimpleFoam needs (p, PIMPLE, laminar turbulenceProperties,
transient schemes); the box is then closed, the flow decays, which is all
the function object cases need.
"""
import argparse
import os
import struct

HEADER = ("FoamFile\n{{\n    version 2.0;\n    format {fmt};\n"
          "{arch}    class {cls};\n    location \"{loc}\";\n"
          "    object {obj};\n}}\n")


def header(cls, loc, obj, fmt="ascii"):
    arch = '    arch "LSB;label=32;scalar=64";\n' if fmt == "binary" else ""
    return HEADER.format(fmt=fmt, arch=arch, cls=cls, loc=loc, obj=obj)


def write(path, text, mode="w"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, mode) as f:
        f.write(text)


def tname(t):
    return "%g" % t


def writeU(case, t, n, U, fmt, nanCell):
    name = tname(t)
    bc = ("boundaryField\n{\n    walls { type fixedValue; value uniform (%r %r %r); }\n}\n"
          % tuple(U))
    head = header("volVectorField", name, "U", fmt) + "dimensions [0 1 -1 0 0 0 0];\n"
    if fmt == "ascii":
        body = "internalField nonuniform List<vector>\n%d\n(\n" % n
        body += "".join("(%r %r %r)\n" % tuple(U) for _ in range(n))
        write(f"{case}/{name}/U", head + body + ");\n" + bc)
        return
    values = []
    for i in range(n):
        values += [float("nan")] * 3 if i == nanCell else list(U)
    raw = struct.pack("<%dd" % (3 * n), *values)
    os.makedirs(f"{case}/{name}", exist_ok=True)
    with open(f"{case}/{name}/U", "wb") as f:
        f.write((head + "internalField nonuniform List<vector> %d(" % n).encode())
        f.write(raw)
        f.write((");\n" + bc).encode())


def flow(a):
    case = a.dir
    x0, x1, y0, y1, z0, z1 = a.box
    nx, ny, nz = a.cells
    times = a.times
    app = "pimpleFoam" if a.pimple else "simpleFoam"
    write(f"{case}/system/controlDict", header("dictionary", "system", "controlDict")
          + f"application {app};\nstartFrom startTime;\nstartTime {tname(times[0])};\n"
          "stopAt endTime;\nendTime 0.002;\ndeltaT 0.001;\nwriteControl timeStep;\n"
          "writeInterval 5;\nwriteFormat ascii;\nwritePrecision 10;\n"
          "timeFormat general;\ntimePrecision 6;\nrunTimeModifiable false;\n")
    write(f"{case}/system/blockMeshDict", header("dictionary", "system", "blockMeshDict")
          + "vertices\n(\n"
          + f"    ({x0} {y0} {z0}) ({x1} {y0} {z0}) ({x1} {y1} {z0}) ({x0} {y1} {z0})\n"
          + f"    ({x0} {y0} {z1}) ({x1} {y0} {z1}) ({x1} {y1} {z1}) ({x0} {y1} {z1})\n);\n"
          + f"blocks\n(\n    hex (0 1 2 3 4 5 6 7) ({nx} {ny} {nz}) simpleGrading (1 1 1)\n);\n"
          + "boundary\n(\n    walls\n    {\n        type wall;\n        faces\n        (\n"
          + "            (0 3 2 1) (4 5 6 7) (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)\n"
          + "        );\n    }\n);\n")
    ddt = "Euler" if a.pimple else "steadyState"
    write(f"{case}/system/fvSchemes", header("dictionary", "system", "fvSchemes")
          + f"ddtSchemes {{ default {ddt}; }}\ngradSchemes {{ default Gauss linear; }}\n"
          "divSchemes { default none; div(phi,U) Gauss linear;"
          " div((nuEff*dev2(T(grad(U))))) Gauss linear; }\n"
          "laplacianSchemes { default Gauss linear corrected; }\n"
          "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n")
    solution = ""
    if a.pimple:
        solution = ("solvers\n{\n    \"(p|pFinal)\" { solver PCG; preconditioner DIC;"
                    " tolerance 1e-8; relTol 0; }\n"
                    "    \"(U|UFinal)\" { solver PBiCGStab; preconditioner DILU;"
                    " tolerance 1e-8; relTol 0; }\n}\n"
                    "PIMPLE\n{\n    nOuterCorrectors 1;\n    nCorrectors 2;\n"
                    "    nNonOrthogonalCorrectors 0;\n    pRefCell 0;\n    pRefValue 0;\n}\n")
    write(f"{case}/system/fvSolution", header("dictionary", "system", "fvSolution") + solution)
    write(f"{case}/constant/transportProperties",
          header("dictionary", "constant", "transportProperties")
          + "transportModel Newtonian;\nnu [0 2 -1 0 0 0 0] 1e-3;\n")
    nanTime, nanCell = None, -1
    if a.nan:
        nanTime, nanCell = a.nan.split(":")
        nanTime, nanCell = float(nanTime), int(nanCell)
    for t in times:
        writeU(case, t, nx * ny * nz, a.U, a.format,
               nanCell if nanTime is not None and abs(t - nanTime) < 1e-12 else -1)
    if a.pimple:
        name = tname(times[0])
        write(f"{case}/{name}/p", header("volScalarField", name, "p")
              + "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
              "boundaryField\n{\n    walls { type zeroGradient; }\n}\n")
        write(f"{case}/constant/turbulenceProperties",
              header("dictionary", "constant", "turbulenceProperties")
              + "simulationType laminar;\n")
        write(f"{case}/system/decomposeParDict",
              header("dictionary", "system", "decomposeParDict")
              + "numberOfSubdomains 2;\nmethod simple;\n"
              "simpleCoeffs { n (2 1 1); delta 0.001; }\n")


def main():
    p = argparse.ArgumentParser()
    sub = p.add_subparsers(dest="cmd", required=True)
    f = sub.add_parser("flow")
    f.add_argument("dir")
    f.add_argument("--box", type=float, nargs=6, default=[0, 2e-3, 0, 1e-3, 0, 1e-3])
    f.add_argument("--cells", type=int, nargs=3, default=[10, 5, 5])
    f.add_argument("--U", type=float, nargs=3, default=[0.02, 0, 0])
    f.add_argument("--times", type=float, nargs="+", default=[0])
    f.add_argument("--format", choices=["ascii", "binary"], default="ascii")
    f.add_argument("--nan")
    f.add_argument("--pimple", action="store_true")
    a = p.parse_args()
    flow(a)


if __name__ == "__main__":
    main()
