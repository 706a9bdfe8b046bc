#!/usr/bin/env python3
"""Plots and tables of the compressionMolding tutorial (PNG + CSV).

  orientation.png/.csv   psi(phi) per coverage (100, 67, 50, 33 %) for each
                         setting, with the affine image of the seeded
                         state (setting "affine": infinitely thin fibers
                         that turn with the matrix) and A_xx
  volumeFraction.png/.csv    bundle volume fraction against x per coverage
  volumeFraction33.png/.csv  bundle volume fraction against x at 33 %
  separation.csv         edge depletion per setting: E, the share of the
                         bundle volume beyond |x| > 0.75 X(t) (X = a h0/h,
                         the tracer charge's half-length), its counting
                         error sigma = sqrt(E (1 - E)/N) (N bundles, the
                         counting unit: a bundle's segments move
                         together), the depletion D = 1 - E/E_tracer; the
                         step to the next setting of the ordering
                         tracer > noContact > contact > friction, paired
                         bundle by bundle (the settings start from the
                         same bundles: smc.pairedDifference), dE_next,
                         sigma_next, z_next; the radial lag of the bundle
                         centres behind the matrix (the tracer's centres),
                         lag, and its step to the next setting, dLag_next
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


def volumeFractionPerCoverage(P, settings):
    """volumeFraction.png/.csv: the bundle volume fraction against x at
    each coverage (the dissertation's Fig. 32 shows it at the start and at
    the end), bins of a fixed width: the charge's half-length X(t) = a h0/h
    over 10"""
    fig, axs = plt.subplots(1, 4, figsize=(14, 3.4), sharey=True)
    rows = []
    for k, (t, cov) in enumerate(smc.COVERAGES):
        X = P["a"]*smc.H0/smc.gap(t)
        edges = np.linspace(-1.3*X, 1.3*X, 27)
        xc = 0.5*(edges[1:] + edges[:-1])
        for s in settings:
            case = f"mold-{s}"
            c = smc.readCloud(case, smc.timeName(case, t))
            phi = smc.volumeProfile(c, t, edges, 2*P["b"])
            axs[k].plot(xc, phi, "o-", ms=3, label=LABELS[s])
            rows += [dict(setting=s, coverage=cov, x=x, volumeFraction=v)
                     for x, v in zip(xc, phi)]
        axs[k].set_title(f"mold coverage {cov} %")
        axs[k].set_xlabel("x [m]")
    axs[0].set_ylabel("bundle volume fraction [-]")
    axs[-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("volumeFraction.png", dpi=120)
    plt.close(fig)
    with open("volumeFraction.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="default")
    ap.add_argument("--settings", default="tracer noContact contact friction")
    a = ap.parse_args()
    P = setup.PRESETS[a.preset]
    settings = a.settings.split()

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

    volumeFractionPerCoverage(P, settings)

    # Volume fraction against x and edge depletion at 33 %
    t = smc.COVERAGES[-1][0]
    X = P["a"]*smc.H0/smc.gap(t)
    edges = np.linspace(-1.25*X, 1.25*X, 26)
    xc = 0.5*(edges[1:] + edges[:-1])
    fig, ax = plt.subplots(figsize=(6, 4))
    prof, sep, bundles = {}, [], {}
    for s in settings:
        case = f"mold-{s}"
        c = smc.readCloud(case, smc.timeName(case, t))
        c0 = smc.readCloud(case, smc.timeName(case, 0))
        prof[s] = smc.volumeProfile(c, t, edges, 2*P["b"])
        ax.plot(xc, prof[s], "o-", ms=3, label=LABELS[s])
        bundles[s] = smc.perBundle(c, EDGE*X, P["nSeg"], s == "tracer")
        V, e, _ = bundles[s]
        E = float((V*e).sum()/V.sum())
        E0 = smc.edgeFraction(c0, EDGE*P["a"])
        # Binomial counting error of E itself (N bundles, the unit)
        sigma = math.sqrt(E*(1 - E)/len(V))
        sep.append(dict(setting=s, E=E, sigma=sigma, N=len(V), E0=E0))
    ref = bundles.get("tracer")
    for i, r in enumerate(sep):
        V, e, x = bundles[r["setting"]]
        if ref is not None and len(ref[0]) == len(V):
            # depletion against particle tracing, and the radial lag of
            # the bundle centres behind the matrix (the tracer's centres)
            r["D"] = 1 - r["E"]/sep[0]["E"] if settings[0] == "tracer" else float("nan")
            r["lag"], r["lag_sigma"] = smc.pairedDifference(
                V, np.abs(ref[2]), np.abs(x))
        else:
            r["D"] = r["lag"] = r["lag_sigma"] = float("nan")
        r["dE_next"] = r["sigma_next"] = r["z_next"] = float("nan")
        if i + 1 < len(sep):
            Vb, eb, _ = bundles[sep[i + 1]["setting"]]
            if len(Vb) == len(V):
                # the step to the next setting, bundle by bundle (paired)
                m, sd = smc.pairedDifference(V, e, eb)
                r["dE_next"], r["sigma_next"] = m, sd
                r["z_next"] = (m/sd if sd > 0 else
                               (0.0 if m == 0 else math.copysign(math.inf, m)))
                # the same for the bundle centres: how much further the
                # next setting holds them back (> 0: more lag)
                r["dLag_next"], r["sigmaLag_next"] = smc.pairedDifference(
                    V, np.abs(x), np.abs(bundles[sep[i + 1]["setting"]][2]))
        r.setdefault("dLag_next", float("nan"))
        r.setdefault("sigmaLag_next", float("nan"))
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
        w = csv.DictWriter(f, fieldnames=["setting", "E", "sigma", "N", "E0", "D",
                                          "dE_next", "sigma_next", "z_next",
                                          "lag", "lag_sigma", "dLag_next",
                                          "sigmaLag_next"])
        w.writeheader()
        w.writerows(sep)

    print(f"edge share at 33 % coverage: E = share of the bundle volume beyond"
          f" |x| > {EDGE} X = {EDGE*X:.4g} m (N = {sep[0]['N']} bundles); steps"
          " to the next setting paired bundle by bundle")
    for r in sep:
        print(f"  {r['setting']:10s} E = {r['E']:.4f} +- {r['sigma']:.4f}"
              f" (start {r['E0']:.4f}), depletion D = {r['D']:.3f}, centre lag"
              f" {r['lag']:.3e} +- {r['lag_sigma']:.1e} m; to next: dE"
              f" {r['dE_next']:.5f} +- {r['sigma_next']:.5f} (z {r['z_next']:.2f}),"
              f" dLag {r['dLag_next']:.3e} +- {r['sigmaLag_next']:.1e} m")
    ax_ = {cov: [r for r in rows if r["coverage"] == cov] for _, cov in smc.COVERAGES}
    for s in settings:
        print(f"  A_xx {s:10s} " + " ".join(
            f"{cov}%: {[r['Axx'] for r in ax_[cov] if r['setting'] == s][0]:.3f}"
            for _, cov in smc.COVERAGES))
    print("written: orientation.png/.csv volumeFraction.png/.csv"
          " volumeFraction33.png/.csv separation.csv")


if __name__ == "__main__":
    main()
