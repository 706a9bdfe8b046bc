#!/usr/bin/python3
# fiberFoam: fiber-segment simulation in OpenFOAM flows
# License: GPL-3.0-or-later
"""plotFountain.py FLOW SERIES SIZE: the outputs of the fountain-flow
tutorial (README.md) from the interFoam case FLOW (the fibers moved live)
and the fiberFoam case SERIES (timeSeries over FLOW's written times).

  snapshots.png       alpha.polymer and the fibers (x-y projection, coloured
                      by |angle| from the x axis) at 0, 1/3, 2/3 and all of
                      the run's piston displacement (full: quarters),
                      cf. Figs. 46-47
  fountain.csv        per snapshot: the front on the centre line, the
                      fiber-free gap between the front and the nearest
                      segment centre in the core |y| < H/4, the fiber-free
                      skin (the smallest wall distance of a segment centre
                      more than H/2 behind the front)
  orientationFront.csv, orientationFront.png
                      the fibers within H/4 of the front at the last
                      snapshot: |angle| of the end-to-end vector from the
                      x axis against the position along the front, s (arc
                      length from the centre line, signed by y), cf. Fig. 48
  statistics.csv      live vs timeSeries at every common write time: the
                      mean x of the fibers' centres, the mean |angle| and
                      A_xx, their differences in standard errors"""
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fountainCase import H, V  # noqa: E402

flow, series, size = sys.argv[1], sys.argv[2], sys.argv[3]
# Snapshots at fractions of the run's final piston displacement
SNAP = [0, 1/3, 2/3, 1] if size != "full" else [0, 0.25, 0.5, 0.75, 1]


def internal(path):
    """internalField of an ASCII volField (nonuniform List)"""
    text = open(path).read()
    i = text.index("internalField")
    m = re.search(r"nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text[i:])
    n = int(m.group(2))
    body = text[i + m.end():]
    nums = np.array(body[:body.index(")\n;")].replace("(", " ").replace(")", " ").split(),
                    float)
    return nums.reshape(n, -1).squeeze()


def ioField(path):
    text = open(path).read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    m = re.search(r"(\d+)\s*([({])", body)
    n = int(m.group(1))
    if n == 0:
        return np.zeros((0,))
    if m.group(2) == "{":
        inner = body[m.end():body.index("}", m.end())]
        vals = [float(v) for v in inner.replace("(", " ").replace(")", " ").split()]
        a = np.tile(vals, (n, 1))
        return a[:, 0] if len(vals) == 1 else a
    inner = body[m.end():body.rindex(")")]
    a = np.array(inner.replace("(", " ").replace(")", " ").split(), float)
    return a.reshape(n, -1).squeeze(axis=1) if a.size == n else a.reshape(n, -1)


def cloud(case, t):
    d = f"{case}/{t}/lagrangian/fiberCloud"
    c = {k: ioField(f"{d}/{k}") for k in
         ("fiberId", "segmentIndex", "direction", "length", "startHinge")}
    c["centre"] = c["startHinge"] + 0.5*c["length"][:, None]*c["direction"]
    return c


def fibers(c):
    """Per fiber: hinges (x-y) and the end-to-end vector"""
    out = {}
    ids = c["fiberId"].astype(int)
    for f in np.unique(ids):
        s = np.where(ids == f)[0]
        s = s[np.argsort(c["segmentIndex"][s])]
        x = np.vstack([c["startHinge"][s], c["startHinge"][s[-1]]
                       + c["length"][s[-1]]*c["direction"][s[-1]]])
        out[f] = (x, x[-1] - x[0], np.mean(c["centre"][s], axis=0))
    return out


def angle(R):
    return np.degrees(np.arctan2(abs(R[1]), abs(R[0])))


cc = internal(f"{flow}/0/C")
xs, ys = np.unique(np.round(cc[:, 0], 12)), np.unique(np.round(cc[:, 1], 12))
dx, nx, ny = xs[1] - xs[0], len(xs), len(ys)
order = np.lexsort((np.round(cc[:, 0], 10), np.round(cc[:, 1], 10)))  # rounded: roundoff
Lx = nx*dx
times = sorted((d for d in os.listdir(flow) if os.path.isdir(f"{flow}/{d}/lagrangian/fiberCloud")),
               key=float)
tStart = float(times[0])


def alphaGrid(t):
    return internal(f"{flow}/{t}/alpha.polymer")[order].reshape(ny, nx)


def frontCurve(a):
    """The front per cell row: x_f(y_j) = dx sum_i alpha_ij (the polymer is
    connected to the piston), as a polyline, and its arc length from y = 0"""
    xf = a.sum(axis=1)*dx
    pts = np.column_stack([xf, ys])
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    s = np.concatenate([[0], np.cumsum(seg)])
    s -= np.interp(0.0, ys, s)
    return pts, s


def toFront(p, pts, s):
    """Distance of point p (x-y) to the front polyline and its arc position"""
    best, sb = np.inf, 0.0
    for k in range(len(pts) - 1):
        a, b = pts[k], pts[k + 1]
        t = np.clip(np.dot(p - a, b - a)/max(np.dot(b - a, b - a), 1e-30), 0, 1)
        d = np.linalg.norm(p - (a + t*(b - a)))
        if d < best:
            best, sb = d, s[k] + t*(s[k + 1] - s[k])
    return best, sb


def nearest(tWant):
    return min(times, key=lambda t: abs(float(t) - tWant))


tEnd = float(times[-1])
snaps = [nearest(tStart + f*(tEnd - tStart)) for f in SNAP]
fig, axes = plt.subplots(len(snaps), 1, figsize=(8, 2.1*len(snaps) + 0.6), squeeze=False,
                         gridspec_kw={"hspace": 0.55})
rows = []
cmap = plt.get_cmap("viridis")
for ax, t in zip(axes[:, 0], snaps):
    a = alphaGrid(t)
    ax.imshow(a, origin="lower", extent=(0, Lx*1e3, -H/2*1e3, H/2*1e3), cmap="Greys",
              vmin=0, vmax=2.5, aspect="equal", interpolation="bilinear")
    pts, s = frontCurve(a)
    ax.plot(pts[:, 0]*1e3, pts[:, 1]*1e3, "r-", lw=0.8)
    fb = fibers(cloud(flow, t))
    for f, (x, R, c) in fb.items():
        ax.plot(x[:, 0]*1e3, x[:, 1]*1e3, "-", lw=0.5, color=cmap(angle(R)/90))
    D = V*float(t)
    ax.set_title(f"t = {float(t):g} s, piston displacement {D*1e3:.2f} mm = {D/H:.2f} H",
                 fontsize=8)
    ax.set_ylabel("y [mm]", fontsize=8)
    ax.tick_params(labelsize=7)
    # The fiber-free front and skin
    centres = cloud(flow, t)["centre"]
    xfc = np.interp(0.0, ys, pts[:, 0])
    core = np.abs(centres[:, 1]) < H/4
    gap = xfc - centres[core, 0].max() if core.any() else np.nan
    behind = centres[:, 0] < xfc - H/2
    skin = (H/2 - np.abs(centres[behind, 1])).min() if behind.any() else np.nan
    rows.append((float(t), D*1e3, D/H, xfc*1e3, gap*1e3, skin*1e3, len(fb)))
axes[-1, 0].set_xlabel("x from the piston [mm] (piston frame: the walls move at -V)",
                       fontsize=8)
sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, 90))
fig.colorbar(sm, ax=axes[:, 0].tolist(), shrink=0.6, label="|angle| from x [deg]")
fig.savefig("snapshots.png", dpi=150)
with open("fountain.csv", "w") as f:
    f.write("time_s,displacement_mm,displacement_H,front_x_mm,frontGap_mm,skin_mm,nFibers\n")
    for r in rows:
        f.write(",".join(f"{v:.6g}" for v in r) + "\n")
print("plotFountain.py: snapshots.png, fountain.csv")
for r in rows:
    print(f"  displacement {r[2]:.2f} H: front at x = {r[3]:.3f} mm, fiber-free gap at the"
          f" front {r[4]:.3f} mm, fiber-free skin {r[5]:.3f} mm, {r[6]} fibers")

# Orientation along the front at the last snapshot
t = snaps[-1]
pts, s = frontCurve(alphaGrid(t))
data = []
for fid, (x, R, c) in fibers(cloud(flow, t)).items():
    d, sf = toFront(c[:2], pts, s)
    if d < H/4:
        data.append((fid, c[0]*1e3, c[1]*1e3, sf*1e3, d*1e3, angle(R)))
data = np.array(data).reshape(-1, 6)
with open("orientationFront.csv", "w") as f:
    f.write("fiberId,x_mm,y_mm,s_mm,distanceToFront_mm,angle_deg\n")
    for r in data:
        f.write(f"{int(r[0])}," + ",".join(f"{v:.6g}" for v in r[1:]) + "\n")
fig, ax = plt.subplots(figsize=(6, 3.5))
if len(data):
    sc = ax.scatter(data[:, 3], data[:, 5], c=data[:, 4], s=8, cmap="plasma")
    fig.colorbar(sc, ax=ax, label="distance to the front [mm]")
    bins = np.linspace(s.min()*1e3, s.max()*1e3, 9)
    k = np.digitize(data[:, 3], bins)
    mids = [(bins[i - 1] + bins[i])/2 for i in range(1, len(bins)) if (k == i).sum() >= 3]
    means = [data[k == i, 5].mean() for i in range(1, len(bins)) if (k == i).sum() >= 3]
    ax.plot(mids, means, "k-o", ms=3, label="bin mean")
    ax.legend(fontsize=8)
ax.set_xlabel("s along the front from the centre line [mm]")
ax.set_ylabel("|angle| from x [deg]")
ax.set_title(f"fibers within H/4 of the front, t = {float(t):g} s", fontsize=9)
fig.tight_layout()
fig.savefig("orientationFront.png", dpi=150)
print(f"plotFountain.py: orientationFront.png, .csv: {len(data)} fibers within H/4 of the front;"
      + (f" |angle| {data[:, 5].mean():.1f} deg mean, {np.mean(data[np.abs(data[:, 3]) < 0.25e3*H, 5]):.1f}"
         f" at |s| < H/4, {np.mean(data[np.abs(data[:, 3]) >= 0.25e3*H, 5]):.1f} beyond"
         if len(data) and (np.abs(data[:, 3]) < 0.25e3*H).any()
         and (np.abs(data[:, 3]) >= 0.25e3*H).any() else ""))

# live vs timeSeries statistics (contacts on: chaotic trajectories)
stats = []
common = [t for t in times if os.path.isdir(f"{series}/{t}/lagrangian/fiberCloud")
          and float(t) > tStart]
worst = 0.0
for t in common:
    vals = []
    for case in (flow, series):
        fb = fibers(cloud(case, t))
        cx = np.array([c[0] for _, R, c in fb.values()])
        ang = np.array([angle(R) for _, R, c in fb.values()])
        axx = np.array([(R[0]/np.linalg.norm(R))**2 for _, R, c in fb.values()])
        vals.append((cx, ang, axx))
    row = [float(t)]
    for q in range(3):
        a, b = vals[0][q], vals[1][q]
        se = np.sqrt(a.var(ddof=1)/len(a) + b.var(ddof=1)/len(b))
        z = (a.mean() - b.mean())/se if se > 0 else 0.0
        worst = max(worst, abs(z))
        row += [a.mean(), b.mean(), z]
    stats.append(row)
with open("statistics.csv", "w") as f:
    f.write("time_s,meanX_live_m,meanX_timeSeries_m,meanX_z,meanAngle_live_deg,"
            "meanAngle_timeSeries_deg,meanAngle_z,Axx_live,Axx_timeSeries,Axx_z\n")
    for r in stats:
        f.write(",".join(f"{v:.8g}" for v in r) + "\n")
if stats:
    r = stats[-1]
    print(f"plotFountain.py: statistics.csv: live vs timeSeries at {len(stats)} write times,"
          f" largest difference {worst:.2f} standard errors; at t = {r[0]:g}: mean x"
          f" {r[1]*1e3:.4f} vs {r[2]*1e3:.4f} mm, mean |angle| {r[4]:.2f} vs {r[5]:.2f} deg,"
          f" A_xx {r[7]:.4f} vs {r[8]:.4f}")
