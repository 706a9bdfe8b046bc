#!/usr/bin/python3
"""The unsteady variant of the restart case: turns the fiber case <fibers>
(made by setup.py, meshed) into one whose flow is flowProvider timeSeries
over a hand-written "finished transient run" <flow>: the restart box's mesh
with the shear flow u = (g(t) y, 0, 0), the shear rate g written at the
times TIMES (timeSeries is linear in time between them), so the fibers see
a flow that changes at every step. The restart at 0.5 lies inside a
bracket: the sampled flow depends on every bit of the step's start time.

usage: unsteadyFlow.py <fibers> <flow>"""
import os
import re
import shutil
import sys

TIMES = [(0, 1.0), (0.3, 1.6), (0.7, 0.6), (1, 1.2)]

HEADER = ("FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class {cls};\n"
          "    location \"{loc}\";\n    object {obj};\n}}\n")


def cellCentresY(blockMeshDict):
    """Cell-centre y of the single-block box, in blockMesh's cell order"""
    text = open(blockMeshDict).read()
    verts = re.search(r"vertices \((.*?)\);", text, re.S).group(1)
    ys = [float(v.split()[1]) for v in re.findall(r"\(([^()]*)\)", verts)]
    n = [int(v) for v in re.search(r"\) \((\d+) (\d+) (\d+)\) simpleGrading", text).groups()]
    y0, y1 = min(ys), max(ys)
    h = (y1 - y0)/n[1]
    return [y0 + (j + 0.5)*h for k in range(n[2]) for j in range(n[1]) for i in range(n[0])]


def main(fibers, flow):
    os.makedirs(flow, exist_ok=True)
    for d in ("system", "constant/polyMesh"):
        shutil.copytree(f"{fibers}/{d}", f"{flow}/{d}", dirs_exist_ok=True)
    with open(f"{flow}/constant/transportProperties", "w") as f:
        f.write(HEADER.format(cls="dictionary", loc="constant", obj="transportProperties")
                + "transportModel Newtonian;\nnu 1;\n")
    ys = cellCentresY(f"{fibers}/system/blockMeshDict")
    patches = re.findall(r"^\s+(\w+) \{ type", open(f"{fibers}/system/blockMeshDict").read(), re.M)
    for t, g in TIMES:
        os.makedirs(f"{flow}/{t:g}", exist_ok=True)
        with open(f"{flow}/{t:g}/U", "w") as f:
            f.write(HEADER.format(cls="volVectorField", loc=f"{t:g}", obj="U"))
            f.write("dimensions [0 1 -1 0 0 0 0];\n")
            f.write(f"internalField nonuniform List<vector>\n{len(ys)}\n(\n")
            f.write("".join(f"({g*y!r} 0 0)\n" for y in ys))
            f.write(")\n;\nboundaryField\n{\n")
            f.write("".join(f"    {p} {{ type zeroGradient; }}\n" for p in patches))
            f.write("}\n")
    # The fiber case samples the flow case's times
    p = f"{fibers}/constant/fiberCloudProperties"
    text = open(p).read()
    text = re.sub(r"flowProvider \{.*?\}\s*\}\n",
                  "flowProvider { model timeSeries; timeSeriesCoeffs"
                  f" {{ case \"{os.path.relpath(flow, fibers)}\"; interpolation cellPoint; }} }}\n",
                  text, flags=re.S)
    open(p, "w").write(text)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
