#!/usr/bin/python3
"""Plots and tables of the snakeOrbit tutorial, from the runs of runs.txt
(snake.py plan) and the linear analysis (stability.py):

- compressionGrowth.png/.csv: growth rate of the bow on the compression
  axis, sigma/edot, against the Forgacs-Mason ratio (eta 2 edot)/(eta gdot)_crit
  (the compression axis of a shear gdot has the rate gdot/2), measured
  (fit of ln(max hinge angle)) and from the analysis (continuous, and
  stepped with the run's time step), both models;
- shearHingeAngle.png/.csv: the largest hinge angle over one flip in
  simple shear against (eta gdot)/(eta gdot)_crit, both models;
- snakeBreakage.png/.csv: beadChain at 10 x Forgacs-Mason in shear, the
  fiber's shape through the snake turn, the largest hinge angle with and
  without breakage, the cuts (breakage.csv);
- onsets.csv: per model the predicted and measured onsets, in Pa and as
  ratios to Forgacs-Mason and to Young & Shelley.
"""
import csv
import glob
import math
import os
import re

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import snake  # noqa: E402
import stability  # noqa: E402

COLOURS = {"beadChain": "tab:blue", "slenderBody": "tab:red"}


def readRuns():
    runs = []
    with open("runs.txt") as f:
        for line in f:
            k = line.split()
            runs.append(dict(name=k[0], model=k[1], flow=k[2], rate=float(k[3]),
                             endTime=float(k[4]), deltaT=float(k[5]),
                             bow=float(k[7]), sigmaU=float(k[9]), breakage=k[10]))
    return runs


def compression(runs):
    rows = []
    for r in runs:
        if r["flow"] != "planarExtension":
            continue
        a = snake.readOrientations(r["name"])
        edot = r["rate"]
        s, _ = snake.fitRate(a[:, 0], a[:, 9], edot)
        Gf, Gb, _ = stability.rateMatrices(r["model"], snake.N, snake.RP, snake.D,
                                           snake.ETA, snake.E, edot)
        sigma = max(np.linalg.eigvals(Gf + Gb).real)
        sImex = stability.imexRate(Gf, Gb, r["deltaT"])
        rows.append(dict(model=r["model"], factor=snake.ETA*edot/snake.onset(r["model"]),
                         ratioFM=snake.fmRatio(snake.ETA*edot), etaEdot=snake.ETA*edot,
                         sigmaMeasured=s/edot, sigmaAnalysis=sigma/edot,
                         sigmaScheme=sImex/edot, maxAngleOverBow=a[:, 9].max()/r["bow"]))
    return rows


def measuredOnset(rows, model):
    """Zero of the measured rate, linear between the bracketing runs."""
    pts = sorted((r["etaEdot"], r["sigmaMeasured"]) for r in rows if r["model"] == model)
    for (e0, s0), (e1, s1) in zip(pts, pts[1:]):
        if s0 < 0 <= s1:
            return e0 + (e1 - e0)*(-s0)/(s1 - s0)
    return math.nan


def writeCsv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.8g}" if isinstance(v, float) else v) for k, v in r.items()})


def plotCompression(rows):
    fig, ax = plt.subplots(figsize=(7.5, 5))
    fm = snake.etaGdotCrit()
    ys = stability.youngShelley(snake.RP, snake.D, snake.E)
    for m in snake.MODELS:
        e0 = snake.onset(m)
        ratios = np.linspace(0.15, 4.5, 60)*e0
        curve = [stability.largestRate(m, snake.N, snake.RP, snake.D, snake.ETA, snake.E,
                                       e/snake.ETA)/(e/snake.ETA) for e in ratios]
        ax.plot(2*ratios/fm, curve, "-", color=COLOURS[m], label=f"{m}: analysis")
        mr = [r for r in rows if r["model"] == m]
        ax.plot([r["ratioFM"] for r in mr], [r["sigmaMeasured"] for r in mr], "o",
                mfc="none", color=COLOURS[m], label=f"{m}: fiberFoam")
        ax.axvline(2*e0/fm, color=COLOURS[m], ls=":", lw=1)
    ax.axvline(1, color="k", ls="--", lw=1, label="Forgacs-Mason")
    ax.axvline(2*ys/fm, color="grey", ls="-.", lw=1, label="Young & Shelley (153.2)")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xscale("log")
    ax.set_ylim(-6, 6)
    ax.set_xlabel(r"$\eta\,2\dot\epsilon\,/\,(\eta\dot\gamma)_{crit}$ (Forgacs-Mason)")
    ax.set_ylabel(r"growth rate of the bow $\sigma/\dot\epsilon$")
    ax.set_title("rp 40, 16 segments, on the compression axis of planar extension")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig("compressionGrowth.png", dpi=120)


def shear(runs):
    rows = []
    for r in runs:
        if r["flow"] != "simpleShear" or r["breakage"] != "none":
            continue
        a = snake.readOrientations(r["name"])
        ratio = snake.ETA*r["rate"]/snake.etaGdotCrit()
        rows.append(dict(model=r["model"], ratioFM=ratio, etaGdot=snake.ETA*r["rate"],
                         maxHingeAngle=a[:, 9].max(), bow=r["bow"],
                         gdotTEnd=a[-1, 0]*r["rate"]))
    return rows


def shearOnset(rows, model, growth=10):
    """Report only: the ratio where the largest angle over the flip reaches
    `growth` x the initial bow (log-linear between the runs)."""
    pts = sorted((r["ratioFM"], r["maxHingeAngle"]/r["bow"]) for r in rows if r["model"] == model)
    for (r0, a0), (r1, a1) in zip(pts, pts[1:]):
        if a0 < growth <= a1:
            f = math.log(growth/a0)/math.log(a1/a0)
            return math.exp(math.log(r0) + f*math.log(r1/r0))
    return math.nan


def plotShear(rows):
    fig, ax = plt.subplots(figsize=(7, 4.8))
    for m in snake.MODELS:
        mr = sorted((r["ratioFM"], r["maxHingeAngle"]) for r in rows if r["model"] == m)
        ax.plot(*zip(*mr), "o-", color=COLOURS[m], label=m)
        ax.axvline(2*snake.onset(m)/snake.etaGdotCrit(), color=COLOURS[m], ls=":", lw=1,
                   label=f"{m}: compression onset (analysis)")
    ax.axhline(snake.SHEAR_BOW, color="grey", lw=0.8, label="initial bow")
    ax.axvline(1, color="k", ls="--", lw=1, label="Forgacs-Mason")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$(\eta\dot\gamma)/(\eta\dot\gamma)_{crit}$")
    ax.set_ylabel("largest hinge angle over one flip [rad]")
    ax.set_title(r"simple shear, from along the flow, $\dot\gamma t$ = 0..100")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig("shearHingeAngle.png", dpi=120)


def readShape(case, time):
    d = f"{case}/{time}/lagrangian/fiberCloud"

    def field(name):
        text = open(f"{d}/{name}").read()
        body = text[text.index("}", text.index("FoamFile")) + 1:]
        m = re.search(r"(\d+)\s*([({])", body)
        n = int(m.group(1))
        if m.group(2) == "{":           # uniform short form N{value}
            inner = body[m.end():body.index("}", m.end())]
            vals = [float(v) for v in inner.replace("(", " ").replace(")", " ").split()]
            return np.tile(vals, (n, 1))
        nums = [float(v) for v in
                body[m.end():body.rindex(")")].replace("(", " ").replace(")", " ").split()]
        return np.array(nums).reshape(n, -1)

    x = field("startHinge")
    p = field("direction")
    l = field("length")[:, 0]
    fid = field("fiberId")[:, 0].astype(int)
    k = field("segmentIndex")[:, 0].astype(int)
    shapes = {}
    for f in np.unique(fid):
        s = np.where(fid == f)[0]
        s = s[np.argsort(k[s])]
        pts = np.vstack([x[s], x[s[-1]] + l[s[-1]]*p[s[-1]]])
        shapes[f] = pts
    return shapes


def times(case):
    out = []
    for t in os.listdir(case):
        try:
            out.append((float(t), t))
        except ValueError:
            pass
    return sorted(out)


def breakage(runs):
    br = [r for r in runs if r["breakage"] != "none"]
    if not br:
        return None
    r = br[0]
    ref = f"shear-{r['model']}-{snake.BREAK_RATIO:g}"
    gdot = r["rate"]
    cuts = list(csv.DictReader(open(glob.glob(f"{r['name']}/postProcessing/fiberCloud/*/breakage.csv")[0])))
    a = snake.readOrientations(ref)
    b = snake.readOrientations(r["name"])
    l = snake.RP*snake.D/snake.N
    thetaC = 2*r["sigmaU"]*l/(snake.E*snake.D)
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(12, 4.8))
    t0, t1 = 36, 50
    ts = [t for t in times(ref) if t0 <= t[0]*gdot <= t1]
    for t, name in ts:
        for pts in readShape(ref, name).values():
            ax0.plot(pts[:, 0], pts[:, 1], "-", lw=1,
                     color=plt.cm.viridis((t*gdot - t0)/(t1 - t0)))
    ax0.set_aspect("equal")
    ax0.set_title(r"beadChain, 10 x Forgacs-Mason, no breakage: shapes at $\dot\gamma t$ = 36..50"
                  "\n(colour: time)", fontsize=9)
    ax0.set_xlabel("x [m]")
    ax0.set_ylabel("y [m]")
    ax1.semilogy(a[:, 0]*gdot, a[:, 9], "-", color="k", label="no breakage")
    for f in np.unique(b[:, 1]):
        s = b[:, 1] == f
        ax1.semilogy(b[s, 0]*gdot, b[s, 9], ".", ms=2, label=f"breakage on, fiber {int(f)}")
    ax1.axhline(thetaC, color="tab:red", ls="--", label=r"$\theta_c$")
    for c in cuts:
        ax1.axvline(float(c["time"])*gdot, color="tab:red", lw=0.6)
    ax1.set_xlabel(r"$\dot\gamma t$")
    ax1.set_ylabel("largest hinge angle [rad]")
    ax1.set_ylim(1e-5, 3)
    ax1.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("snakeBreakage.png", dpi=120)
    rows = [dict(gdotT=float(c["time"])*gdot, parentId=int(c["parentId"]), hinge=int(c["hinge"]),
                 theta=float(c["theta"]), thetaCrit=float(c["thetaCrit"]),
                 orientationFromFlow=math.degrees(math.atan2(a[np.argmin(abs(a[:, 0] - float(c["time"]))), 4],
                                                             a[np.argmin(abs(a[:, 0] - float(c["time"]))), 3])))
            for c in cuts]
    if rows:
        writeCsv("snakeBreakage.csv", rows)
    return rows, thetaC


def main():
    runs = readRuns()
    comp = compression(runs)
    writeCsv("compressionGrowth.csv", comp)
    plotCompression(comp)
    sh = shear(runs)
    if sh:
        writeCsv("shearHingeAngle.csv", sh)
        plotShear(sh)
    fm = snake.etaGdotCrit()
    ys = stability.youngShelley(snake.RP, snake.D, snake.E)
    onsets = []
    print(f"Forgacs-Mason (eta gdot)_crit = {fm:.5g} Pa (compression axis: eta edot = {fm/2:.5g} Pa);"
          f" Young & Shelley eta edot = {ys:.5g} Pa")
    for m in snake.MODELS:
        pred = snake.onset(m)
        meas = measuredOnset(comp, m)
        row = dict(model=m, predictedEtaEdot=pred, measuredEtaEdot=meas,
                   measuredOverPredicted=meas/pred, predictedOverFM=2*pred/fm,
                   measuredOverFM=2*meas/fm, predictedOverYoungShelley=pred/ys,
                   shearOnsetRatioFM=shearOnset(sh, m) if sh else math.nan)
        onsets.append(row)
        print(f"{m}: onset eta edot predicted {pred:.5g} Pa, measured {meas:.5g} Pa"
              f" ({meas/pred - 1:+.2%}); {2*pred/fm:.3f} x Forgacs-Mason,"
              f" {pred/ys:.3f} x Young & Shelley; shear (max angle 10 x bow over a flip)"
              f" at {row['shearOnsetRatioFM']:.3g} x Forgacs-Mason")
    writeCsv("onsets.csv", onsets)
    for r in comp:
        print(f"  {r['model']:>11} {r['factor']:6.3f} x onset: sigma/edot measured {r['sigmaMeasured']:+.5f},"
              f" analysis {r['sigmaAnalysis']:+.5f}, analysis with the run's dt {r['sigmaScheme']:+.5f}")
    for r in sh:
        print(f"  shear {r['model']:>11} {r['ratioFM']:5g} x FM: largest hinge angle {r['maxHingeAngle']:.3g} rad")
    br = breakage(runs)
    if br:
        rows, thetaC = br
        print(f"breakage (beadChain, {snake.BREAK_RATIO:g} x FM, theta_c {thetaC:.3g} rad):"
              f" {len(rows)} cuts", ", ".join(f"at gdot t {r['gdotT']:.2f} hinge {r['hinge']}"
                                               f" (chord at {r['orientationFromFlow']:.0f} deg)" for r in rows))


if __name__ == "__main__":
    main()
