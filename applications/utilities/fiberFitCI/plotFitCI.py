#!/usr/bin/python3
"""Plots of fiberFitCI (applications/utilities/fiberFitCI): for each control
volume of postProcessing/fiberFitCI/summary.csv that was fitted, <name>.png
with the components A_ij along its pathline, the fibers' (markers) against
the fitted Folgar-Tucker solution (lines), and the fiber count.

    plotFitCI.py <postProcessing/fiberFitCI directory>

Only the components that vary are drawn (a planar run has A_xz = A_yz =
A_zz = 0)."""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

comps = ["xx", "xy", "xz", "yy", "yz", "zz"]


def read(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]} if rows else {}


def main(out):
    with open(f"{out}/summary.csv") as f:
        summary = list(csv.DictReader(line for line in f if not line.startswith("#")))
    for s in summary:
        if s["status"] != "fitted":
            continue
        d = read(f"{out}/{s['name']}.csv")
        if not d:
            continue
        t = (d["t"] - d["t"][0])*1e3
        fig, (ax, axn) = plt.subplots(2, 1, figsize=(7, 6), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 1]})
        for k, c in enumerate(comps):
            fa, fb = d[f"fiberA{c}"], d[f"ftA{c}"]
            if max(np.abs(fa).max(), np.abs(fb).max()) < 1e-12:
                continue
            colour = f"C{k}"
            ax.plot(t, fa, "o", color=colour, label=f"fibers A_{c}")
            ax.plot(t, fb, "-", color=colour, label=f"Folgar-Tucker A_{c}")
        ax.set_ylabel("A_ij")
        ax.set_title(f"{s['name']}: C_I = {float(s['CI']):.3g} ({s['closure']}, "
                     f"lambda {float(s['lambda']):.3f})")
        ax.legend(fontsize=7, ncol=2)
        ax.grid(alpha=0.3)
        axn.plot(t, d["nFibers"], "k.-")
        axn.set_ylabel("fibers")
        axn.set_xlabel("time along the pathline [ms]")
        axn.grid(alpha=0.3)
        fig.tight_layout()
        png = f"{out}/{s['name']}.png"
        fig.savefig(png, dpi=100)
        plt.close(fig)
        print(f"plotFitCI: wrote {os.path.relpath(png)}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "postProcessing/fiberFitCI")
