#!/usr/bin/python3
"""Mesh independence of the gate flow (issue 10, section 1): the flow/
case (Moplen 3307) on its mesh h and on h/2 (every block's cell counts
doubled, the same gradings), blockMesh + simpleFoam (converged by
residualControl) each, then
  - the pressure drop: p at the inlet plane x = -6 mm, from a straight-line
    fit of the cell-centre p on the runner's centre line over x in
    [-5.5, -3.5] mm (developed Poiseuille flow: p is linear in x there, so
    the fit is exact whatever h);
  - the gate's centre-line speed at x = 0.5 mm (mid-land): a quadratic
    fit in y through the 4 cell centres nearest y = 0 in the cell column
    nearest x = 0.5 mm (the profile is smooth there; the fit's error is
    O(h^4) in the profile);
and writes meshStudy.csv with both and their relative change, which must
be below 1 %.

simpleFoam stops at residualControl (p 1e-6, U 1e-7) or at 3000
iterations; the h/2 mesh ends there with initial residuals near 1e-8 (p)
and 4e-8 (Ux), written to the table with the iteration count.

    meshStudy.py [--reuse] [workDir]   (default: meshStudy; about 3 minutes;
                                        --reuse: evaluate runs already there)"""
import os
import re
import shutil
import subprocess
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
args = [a for a in sys.argv[1:] if a != "--reuse"]
reuse = "--reuse" in sys.argv[1:]
work = os.path.abspath(args[0] if args else "meshStudy")
RHO, NU0 = 900.0, 1700.0/900.0


def internalField(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    n = int(m.group(2))
    body = text[m.end():]
    if m.group(1) == "scalar":
        return np.array(body.split()[:n], float)
    vals = re.findall(r"\(([^()]*)\)", body)[:n]
    return np.array([v.split() for v in vals], float)


def run(name, refine):
    case = os.path.join(work, name)
    if not (reuse and os.path.isfile(f"{case}/log.postProcess")):
        simulate(case, refine)
    return evaluate(case, name)


def simulate(case, refine):
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(here, "flow"), case)
    shutil.copytree(f"{case}/0.orig", f"{case}/0")
    tp = f"{case}/constant/transportProperties"
    text = open(tp).read()
    open(tp, "w").write(re.sub(r"(?m)^(\s*nu0\s+)[^;]*;", rf"\g<1>{NU0!r};", text))
    if refine:
        bm = f"{case}/system/blockMeshDict"
        text = open(bm).read()
        text = re.sub(r"\((\d+) (\d+) 1\) simpleGrading",
                      lambda m: f"({2*int(m.group(1))} {2*int(m.group(2))} 1) simpleGrading", text)
        open(bm, "w").write(text)
    for app in (["blockMesh"], ["simpleFoam"],
                ["postProcess", "-latestTime", "-func", "writeCellCentres"]):
        with open(f"{case}/log.{app[0]}", "w") as log:
            if subprocess.call(app, cwd=case, stdout=log, stderr=subprocess.STDOUT) != 0:
                sys.exit(f"meshStudy: {app[0]} failed in {case}")


def evaluate(case, name):
    log = open(f"{case}/log.simpleFoam").read()
    iters = re.findall(r"SIMPLE solution converged in (\d+) iterations", log)
    if not iters:
        iters = [str(len(re.findall(r"(?m)^Time = ", log)))]
    res = {f: float(re.findall(rf"Solving for {f}, Initial residual = (\S+),", log)[-1])
           for f in ("Ux", "Uy", "p")}
    t = max((d for d in os.listdir(case) if re.fullmatch(r"[0-9.]+", d) and d != "0"), key=float)
    C = internalField(f"{case}/{t}/C")
    p = internalField(f"{case}/{t}/p")
    U = internalField(f"{case}/{t}/U")
    # pressure drop: the runner's centre line (the cells nearest y = 0)
    x, y = C[:, 0], C[:, 1]
    yc = np.min(np.abs(y[(x > -5.5e-3) & (x < -3.5e-3)]))
    line = (x > -5.5e-3) & (x < -3.5e-3) & (np.abs(np.abs(y) - yc) < 1e-9)
    a, b = np.polyfit(x[line], p[line], 1)
    dp = RHO*(a*(-6e-3) + b)
    # gate centre-line speed at mid-land
    inGate = (x > 0) & (x < 1e-3)
    xc = x[inGate][np.argmin(np.abs(x[inGate] - 0.5e-3))]
    col = np.where(inGate & (np.abs(x - xc) < 1e-9))[0]
    near = col[np.argsort(np.abs(y[col]))[:4]]
    c2 = np.polyfit(y[near], U[near, 0], 2)
    return {"mesh": name, "cells": len(p), "iterations": int(iters[-1]),
            "residuals": " ".join(f"{k} {v:.1e}" for k, v in res.items()),
            "pressureDrop_Pa": dp, "gateCentreSpeed_m/s": float(np.polyval(c2, 0.0))}


os.makedirs(work, exist_ok=True)
rows = [run("h", False), run("h2", True)]
dp = rows[1]["pressureDrop_Pa"]/rows[0]["pressureDrop_Pa"] - 1
du = rows[1]["gateCentreSpeed_m/s"]/rows[0]["gateCentreSpeed_m/s"] - 1
with open("meshStudy.csv", "w") as f:
    f.write("mesh,cells,iterations,finalResiduals,pressureDrop_Pa,gateCentreSpeed_m/s\n")
    for r in rows:
        f.write(f"{r['mesh']},{r['cells']},{r['iterations']},{r['residuals']},"
                f"{r['pressureDrop_Pa']:.6g},{r['gateCentreSpeed_m/s']:.6g}\n")
    f.write(f"relative change h -> h/2,,,,{dp:.3e},{du:.3e}\n")
for r in rows:
    print(f"meshStudy: {r['mesh']:>3}: {r['cells']} cells, {r['iterations']} iterations "
          f"(final residuals {r['residuals']}), "
          f"pressure drop {r['pressureDrop_Pa']:.6g} Pa, gate centre speed "
          f"{r['gateCentreSpeed_m/s']:.6g} m/s")
print(f"meshStudy: h -> h/2: pressure drop {100*dp:+.3f} %, gate centre speed {100*du:+.3f} %"
      f" ({'within' if abs(dp) < 0.01 and abs(du) < 0.01 else 'NOT within'} 1 %)")
sys.exit(0 if abs(dp) < 0.01 and abs(du) < 0.01 else 1)
