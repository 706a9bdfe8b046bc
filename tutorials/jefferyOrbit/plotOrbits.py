#!/usr/bin/python3
"""Plots phi(t) of the jefferyOrbit runs against Jeffery's solution and
tabulates the periods.

    plotOrbits.py caseDir [caseDir ...]

Each caseDir is a fiberFoam run with orientation records; its
hydrodynamics model is read from constant/fiberCloudProperties. Writes
jefferyOrbits.png and periods.csv in the current directory and prints the
table. Shear rate 1/s (the Couette case: walls at +-0.5 m moving at
+-0.5 m/s)."""
import csv
import os
import re
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:     # bin/fiberFoam-setup installs it; the table still works
    plt = None

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import orbits  # noqa: E402

gdot = 1.0
cases = sys.argv[1:]
if not cases:
    sys.exit(__doc__)

rows = []
if plt:
    fig, axes = plt.subplots(len(cases), 1, figsize=(8, 3.5*len(cases)), squeeze=False)
for k, case in enumerate(cases):
    props = open(f"{case}/constant/fiberCloudProperties").read()
    model = re.search(r"hydrodynamics\s*\{\s*model\s+(\w+)\s*;", props).group(1)
    d = orbits.readDiameter(case)
    lengths = orbits.readFibers(case)
    for fid, (t, e, angle) in sorted(orbits.readOrientations(case).items()):
        rp = lengths[fid]/d
        re_, Tth = orbits.theory(model, rp, gdot)
        T = orbits.period(t, e[:, 0])
        rows.append({"case": os.path.basename(os.path.normpath(case)),
                     "model": model, "fiberId": fid, "rp": f"{rp:.6g}",
                     "T_sim": f"{T:.6f}" if T else "",
                     "T_theory": f"{Tth:.6f}",
                     "relError": f"{T/Tth - 1:.3e}" if T else "",
                     "maxHingeAngle": f"{angle.max():.2e}"})
        if plt:
            ax = axes[k, 0]
            ax.plot(t*gdot, orbits.phi(e), lw=3, alpha=0.6, label=f"fiber {fid}: rp {rp:g}")
            # black on top: the simulation lies under it where they agree
            ax.plot(t*gdot, orbits.jefferyPhi(t, re_, Tth), "k--", lw=0.8)
    if not plt:
        continue
    ax.set_title(f"{model} (black dashed: Jeffery, {'N beads' if model == 'beadChain' else 'Cox re'})")
    ax.set_xlabel(r"$\dot\gamma t$")
    ax.set_ylabel(r"$\phi$ [rad]")
    ax.legend(fontsize=8)
if plt:
    fig.tight_layout()
    fig.savefig("jefferyOrbits.png", dpi=120)

with open("periods.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
for r in rows:
    print(f"{r['case']:>12} {r['model']:>12} rp {r['rp']:>4}  T {r['T_sim']:>11}"
          f"  theory {r['T_theory']:>11}  rel {r['relError']:>10}  maxHinge {r['maxHingeAngle']}")
print("wrote periods.csv" + (", jefferyOrbits.png" if plt else
      " (no matplotlib: no jefferyOrbits.png; run bin/fiberFoam-setup)"))
