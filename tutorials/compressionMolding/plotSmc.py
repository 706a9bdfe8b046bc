#!/usr/bin/env python3
"""Plots and tables of the compressionMolding tutorial (PNG + CSV).

  orientation.png/.csv   psi(phi) per coverage (100, 67, 50, 33 %) for each
                         setting, with the affine image of the seeded
                         state (setting "affine": infinitely thin fibers
                         that turn with the matrix) and A_xx
  volumeFraction33.png/.csv  bundle volume fraction against x at 33 %
  separation.csv         edge depletion per setting: E, the share of the
                         bundle volume beyond |x| > 0.75 X(t) (X = a h0/h,
                         the tracer charge's half-length), its counting
                         error sigma = sqrt(E (1 - E)/N), N the number of
                         bundles (the segments of a bundle move together,
                         so the bundle is the counting unit), and the
                         z-scores of the ordering tracer > noContact >
                         contact > friction: (E_i - E_j)/sqrt(s_i^2 + s_j^2)
"""
import argparse
import csv
import math

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import setup  # noqa: E402
import smc  # noqa: E402

EDGE = 0.75
LABELS = {"tracer": "particle tracing", "noContact": "no contacts",
          "contact": "contacts, no friction", "friction": "contacts, mu 0.5"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="default")
    ap.add_argument("--settings", default="tracer noContact contact friction")
    a = ap.parse_args()
    P = setup.PRESETS[a.preset]
    settings = a.settings.split()
    nBundles = {}

    # Orientation per coverage
    fig, axs = plt.subplots(1, 4, figsize=(14, 3.4), sharey=True)
    rows = []
    for k, (t, cov) in enumerate(smc.COVERAGES):
        ax = axs[k]
        stretch = smc.H0/smc.gap(t)
        for s in settings:
            case = f"mold-{s}"
            c = smc.readCloud(case, smc.timeName(case, t))
            phi, ps = smc.psi(c)
            ax.plot(phi, ps, "o-", ms=3, label=LABELS[s])
            rows += [dict(setting=s, coverage=cov, phi=f, psi=v, Axx=smc.Axx(c))
                     for f, v in zip(phi, ps)]
        # The affine image of the seeded state (an infinitely thin fiber
        # that turns with the matrix: p -> F p/|F p|, F = diag(h0/h, 1))
        c0 = smc.readCloud(f"mold-{settings[-1]}", "0")
        c0["direction"] = c0["direction"]*np.array([stretch, 1.0, 1/stretch])
        phi, ps = smc.psi(c0)
        ax.plot(phi, ps, "k--", lw=1, label="affine image of the start")
        rows += [dict(setting="affine", coverage=cov, phi=f, psi=v,
                      Axx=smc.Axx(c0)) for f, v in zip(phi, ps)]
        ax.set_title(f"mold coverage {cov} %")
        ax.set_xlabel("phi [rad]")
        ax.set_xlim(-math.pi/2, math.pi/2)
    axs[0].set_ylabel("psi(phi)")
    axs[-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("orientation.png", dpi=120)
    with open("orientation.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    # Volume fraction against x and edge depletion at 33 %
    t = smc.COVERAGES[-1][0]
    X = P["a"]*smc.H0/smc.gap(t)
    edges = np.linspace(-1.25*X, 1.25*X, 26)
    xc = 0.5*(edges[1:] + edges[:-1])
    fig, ax = plt.subplots(figsize=(6, 4))
    prof, sep = {}, []
    for s in settings:
        case = f"mold-{s}"
        c = smc.readCloud(case, smc.timeName(case, t))
        c0 = smc.readCloud(case, smc.timeName(case, 0))
        # Bundles (the tracer's particles are its bundles' segments)
        nBundles[s] = (len(c0["fiberId"])/P["nSeg"] if s == "tracer"
                       else len(np.unique(c0["fiberId"])))
        prof[s] = smc.volumeProfile(c, t, edges, 2*P["b"])
        ax.plot(xc, prof[s], "o-", ms=3, label=LABELS[s])
        E = smc.edgeFraction(c, EDGE*X)
        E0 = smc.edgeFraction(c0, EDGE*P["a"])
        sep.append(dict(setting=s, E=E, E0=E0))
    nb = max(nBundles.values())
    for r in sep:
        r["N"] = nb
        r["sigma"] = math.sqrt(r["E"]*(1 - r["E"])/nb)
    for i in range(len(sep) - 1):
        a_, b_ = sep[i], sep[i + 1]
        a_["z_next"] = (a_["E"] - b_["E"])/math.hypot(a_["sigma"], b_["sigma"])
    sep[-1]["z_next"] = float("nan")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("bundle volume fraction [-]")
    ax.set_title("33 % mold coverage")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig("volumeFraction33.png", dpi=120)
    with open("volumeFraction33.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["x"] + settings)
        for k in range(len(xc)):
            w.writerow([xc[k]] + [prof[s][k] for s in settings])
    with open("separation.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["setting", "E", "sigma", "N", "E0",
                                          "z_next"])
        w.writeheader()
        w.writerows(sep)

    print(f"edge depletion at 33 % coverage: share of bundle volume beyond"
          f" |x| > {EDGE} X = {EDGE*X:.4g} m (N = {nb} bundles)")
    for r in sep:
        print(f"  {r['setting']:10s} E = {r['E']:.4f} +- {r['sigma']:.4f}"
              f" (start {r['E0']:.4f}), z to next {r['z_next']:.2f}")
    ax_ = {cov: [r for r in rows if r["coverage"] == cov] for _, cov in smc.COVERAGES}
    for s in settings:
        print(f"  A_xx {s:10s} " + " ".join(
            f"{cov}%: {[r['Axx'] for r in ax_[cov] if r['setting'] == s][0]:.3f}"
            for _, cov in smc.COVERAGES))
    print("written: orientation.png/.csv volumeFraction33.png/.csv separation.csv")


if __name__ == "__main__":
    main()
