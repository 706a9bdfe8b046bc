#!/usr/bin/python3
"""Pictures and tables of the gateContraction runs.

    plotGate.py fibers-<fiber>-<matrix> [...]

Each argument is a fiberFoam case of the tutorial; its flow case is the
one its constant/fiberCloudProperties names. Writes in the current
directory:

    lengthDistributions.png/.csv  cumulative length distributions before
                                  and after the gate (crossings of the
                                  planes beforeGate and afterGate, and the
                                  outlet), by number and by length (the
                                  fraction of the total fiber length in
                                  fibers shorter than L: Ramirez 2014, eq. 15)
    orientationAfterGate.png/.csv the in-plane angle of the segments of the
                                  fibers past the gate's exit at the last
                                  write, length weighted
    breakageMap.png, breakage.csv where hinges broke, over the flow's shear
                                  rate; per cut its region and whether the
                                  flow decelerates there (u.grad|u| < 0)
    flowCheck.csv                 per flow: pressure drop, Re, and the
                                  Moplen 500 / Moplen 3307 comparison
    summary.csv                   per pair: cuts per fiber, mean lengths
                                  before and after the gate, C_I per
                                  control volume of fiberFitCI (also printed)
"""
import csv
import glob
import os
import re
import sys

import numpy as np

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri as mtri
except ImportError:     # bin/fiberFoam-setup installs it; the tables still work
    plt = None

RHO = 900.0                 # melt density [kg/m^3] (Allrun, material/rho)
GATE = (0.0, 1e-3)          # the gate land [m]
H_GATE, H_RUNNER = 1e-3, 4e-3
U_IN = 0.39                 # inlet mean velocity [m/s]


# ------------------------------------------------------------------ reading
def readField(path):
    """An ASCII IOField (Lagrangian) as a numpy array"""
    with open(path) as f:
        text = f.read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    m = re.search(r"(\d+)\s*([({])", body)
    n = int(m.group(1))
    if m.group(2) == "{":  # uniform short form  N{value}
        inner = body[m.end():body.index("}", m.end())]
        vals = [float(v) for v in inner.replace("(", " ").replace(")", " ").split()]
        a = np.tile(vals, (n, 1))
        return a[:, 0] if len(vals) == 1 else a
    inner = body[m.end():body.rindex(")")]
    a = np.array(inner.replace("(", " ").replace(")", " ").split(), float)
    return a.reshape(n, -1).squeeze(axis=1) if a.size == n else a.reshape(n, -1)


def internalField(path):
    """The internalField of an ASCII volField (nonuniform List)"""
    with open(path) as f:
        text = f.read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", text)
    n = int(m.group(1))
    end = text.index("boundaryField", m.end())
    body = text[m.end():text.rindex(")", 0, end)]
    a = np.array(body.replace("(", " ").replace(")", " ").split(), float)
    return a.reshape(n, -1).squeeze(axis=1) if a.size == n else a.reshape(n, -1)


def times(case):
    """Time names with a cloud, sorted by value"""
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(f"{case}/{d}/lagrangian/fiberCloud"):
            out.append((t, d))
    return [d for t, d in sorted(out)]


def readCloud(case, time):
    d = f"{case}/{time}/lagrangian/fiberCloud"
    return {n: readField(f"{d}/{n}") for n in
            ("fiberId", "direction", "length", "startHinge", "status")}


def records(case, name):
    rows = []
    for path in sorted(glob.glob(f"{case}/postProcessing/fiberCloud/*/{name}.csv")):
        with open(path) as f:
            rows += list(csv.DictReader(f))
    return rows


def fiberLengths(cloud):
    ids = cloud["fiberId"].astype(int)
    u, inv = np.unique(ids, return_inverse=True)
    return u, np.bincount(inv, weights=cloud["length"])


def flowOf(case):
    text = open(f"{case}/constant/fiberCloudProperties").read()
    rel = re.search(r'case\s+"([^"]+)"', text).group(1)
    return os.path.normpath(os.path.join(case, rel))


def latest(flow):
    ts = [d for d in os.listdir(flow) if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"]
    return max(ts, key=float)


def readFlow(flow):
    t = f"{flow}/{latest(flow)}"
    G = internalField(f"{t}/grad(U)").reshape(-1, 3, 3)
    D = 0.5 * (G + G.transpose(0, 2, 1))
    U = internalField(f"{t}/U")
    return {"C": internalField(f"{t}/C"), "U": U, "p": internalField(f"{t}/p"),
            "nu": internalField(f"{t}/nu"), "G": G,
            "gdot": np.sqrt(2 * (D * D).sum(axis=(1, 2))),
            # u.grad|u| = u_i u_j d_i u_j/|u|: < 0 where the flow decelerates
            "accel": np.einsum("ci,cj,cij->c", U, U, G)
            / np.maximum(np.linalg.norm(U, axis=1), 1e-30)}


def inFluid(x, y):
    inGate = (x >= GATE[0]) & (x <= GATE[1])
    return np.where(inGate, np.abs(y) <= 0.5 * H_GATE, np.abs(y) <= 0.5 * H_RUNNER)


def cdf(lengths):
    """Sorted lengths, the cumulative fraction by number and by length"""
    L = np.sort(np.asarray(lengths, float))
    if L.size == 0:
        return L, L, L
    return L, np.arange(1, L.size + 1) / L.size, np.cumsum(L) / L.sum()


def weightedMean(lengths):
    L = np.asarray(lengths, float)
    return (L * L).sum() / L.sum() if L.size else float("nan")


def fmt(v):
    return f"{v:.4g}" if isinstance(v, float) else str(v)


# ------------------------------------------------------------------- flows
cases = sys.argv[1:]
if not cases:
    sys.exit(__doc__)
flows = {}
for case in cases:
    flows.setdefault(flowOf(case), None)
for flow in flows:
    flows[flow] = readFlow(flow)

flowRows, dps = [], {}
for flow, F in flows.items():
    x = F["C"][:, 0]
    inlet = x < x.min() + 1e-4
    dp = dps[flow] = RHO * F["p"][inlet].mean()
    eta = RHO * F["nu"]
    gate = (x > GATE[0]) & (x < GATE[1])
    # Re with the gate's mean velocity and height and the smallest
    # viscosity anywhere (an upper bound), and the runner's with its mean eta
    ReGate = RHO * U_IN * H_RUNNER / H_GATE * H_GATE / eta.min()
    ReRunner = RHO * U_IN * H_RUNNER / eta[x < -1e-3].mean()
    flowRows.append({"flow": os.path.basename(flow), "pressureDrop_Pa": dp,
                     "Umax_m/s": np.linalg.norm(F["U"], axis=1).max(),
                     "gdotMaxGate_1/s": F["gdot"][gate].max(),
                     "etaMin_Pa.s": eta.min(), "etaMax_Pa.s": eta.max(),
                     "ReGateBound": ReGate, "ReRunner": ReRunner})
names = list(flows)
if len(names) == 2:
    (fa, A), (fb, B) = sorted(flows.items())     # moplen3307, moplen500
    dU = np.linalg.norm(A["U"] - B["U"], axis=1).max() / np.linalg.norm(A["U"], axis=1).max()
    rNu = B["nu"] / A["nu"]
    mask = np.abs(A["p"]) > 0.05 * np.abs(A["p"]).max()
    rP = B["p"][mask] / A["p"][mask]
    flowRows.append({"flow": f"{os.path.basename(fb)}/{os.path.basename(fa)}",
                     "maxRelDiffU": dU, "etaRatioMin": rNu.min(),
                     "etaRatioMax": rNu.max(), "pRatioMin": rP.min(),
                     "pRatioMax": rP.max(),
                     "pressureDropRatio": dps[fb] / dps[fa]})
keys = []
for r in flowRows:
    keys += [k for k in r if k not in keys]
with open("flowCheck.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=keys)
    w.writeheader()
    w.writerows({k: fmt(v) for k, v in r.items()} for r in flowRows)
print("Flow (flowCheck.csv):")
for r in flowRows:
    print("  " + ", ".join(f"{k} {fmt(v)}" for k, v in r.items()))

# ------------------------------------------------------------------- pairs
def fitCI(case):
    """C_I per control volume from fiberFitCI's summary.csv (NaN where the
    volume was skipped: too few fibers near its pathline)"""
    out = {}
    path = f"{case}/postProcessing/fiberFitCI/summary.csv"
    if not os.path.isfile(path):
        return out
    with open(path) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            ok = r["status"] == "fitted"
            out[f"CI_{r['name']}"] = float(r["CI"]) if ok else float("nan")
            out[f"ciFloor_{r['name']}"] = float(r["ciFloor"]) if ok else float("nan")
            out[f"fibersNear_{r['name']}"] = f"{r['minFibers']}-{r['maxFibers']}"
    return out


summary, distRows, orientRows, cutRows, pairs = [], [], [], [], {}
bins = np.linspace(-90, 90, 19)
for case in cases:
    name = os.path.basename(os.path.normpath(case)).replace("fibers-", "")
    F = flows[flowOf(case)]
    ts = times(case)
    first, last = readCloud(case, ts[0]), readCloud(case, ts[-1])
    _, L0 = fiberLengths(first)
    before = [float(r["contourLength"]) for r in records(case, "crossings_beforeGate")
              if int(r["direction"]) > 0]
    after = [float(r["contourLength"]) for r in records(case, "crossings_afterGate")
             if int(r["direction"]) > 0]
    outlet = [float(r["contourLength"]) for r in records(case, "crossings_outlet")]
    cuts = records(case, "breakage")
    # orientation of the segments of fibers past the gate's exit
    ids = last["fiberId"].astype(int)
    mid = last["startHinge"] + 0.5 * last["length"][:, None] * last["direction"]
    u, inv = np.unique(ids, return_inverse=True)
    com = np.bincount(inv, weights=last["length"] * mid[:, 0]) \
        / np.bincount(inv, weights=last["length"])
    past = com[inv] > GATE[1]
    p = last["direction"][past]
    phi = np.degrees(np.arctan2(p[:, 1], p[:, 0]))
    phi = (phi + 90) % 180 - 90
    hist, _ = np.histogram(phi, bins, weights=last["length"][past])
    hist = hist / hist.sum() if hist.sum() > 0 else hist
    for c, h in zip(0.5 * (bins[1:] + bins[:-1]), hist):
        orientRows.append({"pair": name, "phi_deg": c, "fraction": h})
    # the cuts: region and the flow's acceleration at the nearest cell
    xy = np.array([[float(r["x"]), float(r["y"])] for r in cuts]).reshape(-1, 2)
    regions = {"runner": 0, "gate": 0, "expansion": 0, "cavity": 0}
    nDecel = 0
    for r, q in zip(cuts, xy):
        k = np.argmin(((F["C"][:, :2] - q) ** 2).sum(axis=1))
        reg = ("runner" if q[0] < GATE[0] else "gate" if q[0] <= GATE[1]
               else "expansion" if q[0] <= 3e-3 else "cavity")
        regions[reg] += 1
        nDecel += F["accel"][k] < 0
        cutRows.append({"pair": name, "time": r["time"], "x": q[0], "y": q[1],
                        "theta": r["theta"], "thetaCrit": r["thetaCrit"],
                        "region": reg, "gdot_1/s": F["gdot"][k],
                        "uGradMagU_m/s2": F["accel"][k]})
    for where, data in (("seeded", L0), ("beforeGate", before),
                        ("afterGate", after), ("outlet", outlet)):
        L, fN, fL = cdf(data)
        distRows += [{"pair": name, "where": where, "L_m": a, "F_number": b,
                      "F_length": c} for a, b, c in zip(L, fN, fL)]
    pairs[name] = {"seeded": L0, "beforeGate": before, "afterGate": after,
                   "outlet": outlet, "cuts": xy, "flow": flowOf(case)}
    n0 = len(L0)
    summary.append({
        "pair": name, "fibersSeeded": n0, "cuts": len(cuts),
        "cutsPerFiber": len(cuts) / n0,
        "fibersBeforeGate": len(before), "fibersAfterGate": len(after),
        "fibersAtOutlet": len(outlet),
        "lengthPastGateFraction": sum(after) / L0.sum(),
        "meanL_before_mm": 1e3 * np.mean(before) if before else float("nan"),
        "meanL_after_mm": 1e3 * np.mean(after) if after else float("nan"),
        "weightedL_before_mm": 1e3 * weightedMean(before),
        "weightedL_after_mm": 1e3 * weightedMean(after),
        "cutsRunner": regions["runner"], "cutsGate": regions["gate"],
        "cutsExpansion": regions["expansion"], "cutsCavity": regions["cavity"],
        "cutsDecelerating": int(nDecel),
        "thetaCritMedian": float(np.median([float(r["thetaCrit"]) for r in cuts]))
        if cuts else float("nan"),
        **fitCI(case)})


def writeCsv(path, rows):
    if not rows:
        open(path, "w").close()
        return
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows({k: fmt(v) for k, v in r.items()} for r in rows)


writeCsv("summary.csv", summary)
writeCsv("lengthDistributions.csv", distRows)
writeCsv("orientationAfterGate.csv", orientRows)
writeCsv("breakage.csv", cutRows)

cols = ["pair", "fibersSeeded", "cuts", "cutsPerFiber", "fibersAfterGate",
        "meanL_before_mm", "meanL_after_mm", "weightedL_before_mm",
        "weightedL_after_mm", "cutsGate", "cutsExpansion", "cutsDecelerating"]
cols += [k for k in summary[0] if k.startswith(("CI_", "ciFloor_"))] if summary else []
print("\nSummary (summary.csv; lengths from the crossing records):")
print("  " + " ".join(f"{c:>16}" if i else f"{c:<18}" for i, c in enumerate(cols)))
for r in summary:
    print("  " + " ".join(f"{fmt(r[c]):>16}" if i else f"{r[c]:<18}"
                          for i, c in enumerate(cols)))

if plt is None:
    print("no matplotlib: tables only")
    sys.exit(0)

# ----------------------------------------------------------------- pictures
fig, axes = plt.subplots(1, len(pairs), figsize=(4.2 * len(pairs), 3.8),
                         squeeze=False, sharey=True)
for ax, (name, P) in zip(axes[0], pairs.items()):
    for where, colour in (("beforeGate", "C0"), ("afterGate", "C3"), ("outlet", "C2")):
        L, fN, fL = cdf(P[where])
        if L.size == 0:
            continue
        ax.step(1e3 * L, fN, where="post", color=colour, ls="--",
                label=f"{where}, number ({L.size})")
        ax.step(1e3 * L, fL, where="post", color=colour,
                label=f"{where}, length")
    ax.set_title(name)
    ax.set_xlabel("fiber length L [mm]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
axes[0][0].set_ylabel("fraction shorter than L")
fig.tight_layout()
fig.savefig("lengthDistributions.png", dpi=120)

fig, ax = plt.subplots(figsize=(6, 4))
centres = 0.5 * (bins[1:] + bins[:-1])
for k, name in enumerate(pairs):
    h = [r["fraction"] for r in orientRows if r["pair"] == name]
    ax.bar(centres + (k - 1.5) * 2, h, width=2, label=name)
ax.set_xlabel("in-plane angle from the flow direction x [deg]")
ax.set_ylabel("length fraction")
ax.set_title(f"segments of the fibers past the gate (x > {1e3 * GATE[1]:g} mm), last write")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig("orientationAfterGate.png", dpi=120)

byFlow = {}
for name, P in pairs.items():
    byFlow.setdefault(P["flow"], []).append(name)
fig, axes = plt.subplots(len(byFlow), 1, figsize=(10, 3.2 * len(byFlow)), squeeze=False)
markers = {"hemp": "o", "ramie": "^"}
for ax, (flow, names_) in zip(axes[:, 0], byFlow.items()):
    F = flows[flow]
    x, y = 1e3 * F["C"][:, 0], 1e3 * F["C"][:, 1]
    tri = mtri.Triangulation(x, y)
    cx, cy = x[tri.triangles].mean(axis=1), y[tri.triangles].mean(axis=1)
    tri.set_mask(~inFluid(1e-3 * cx, 1e-3 * cy))
    cs = ax.tricontourf(tri, np.log10(np.maximum(F["gdot"], 1)), levels=30, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="log10 shear rate [1/s]")
    for name in names_:
        q = pairs[name]["cuts"]
        ax.scatter(1e3 * q[:, 0], 1e3 * q[:, 1], s=14, marker=markers.get(name.split("-")[0], "s"),
                   facecolor="none", edgecolor="w" if "hemp" in name else "r",
                   label=f"{name}: {len(q)} cuts")
    ax.set_xlim(-3.5, 6)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"where hinges broke, over the shear rate of {os.path.basename(flow)}")
    ax.legend(fontsize=8, loc="upper right")
fig.tight_layout()
fig.savefig("breakageMap.png", dpi=120)
print("\nWrote lengthDistributions.png orientationAfterGate.png breakageMap.png "
      "and summary.csv lengthDistributions.csv orientationAfterGate.csv "
      "breakage.csv flowCheck.csv")
