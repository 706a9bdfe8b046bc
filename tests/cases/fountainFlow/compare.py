#!/usr/bin/python3
# fiberFoam: fiber-segment simulation in OpenFOAM flows
# License: GPL-3.0-or-later
"""compare.py FLOW SERIES: the fibers moved live inside interFoam (the
fiberCloud function object, clouds written into FLOW) against fiberFoam
with flowProvider timeSeries over FLOW's written times (SERIES), no
contacts: a deterministic comparison of the fibers' centres of mass at
every common write time, on the fibers whose segment centres stayed more
than 2 cells from alpha = 0.5 at every write time in both runs.

The bound (README.md of tutorials/fountainFlow, "The two providers").
The live provider samples the solver's own fields at the step start t_n;
timeSeries samples their linear interpolation between the written times
t_i <= t_n <= t_i+1 (write interval W). At a fixed point the error of the
linear interpolation is
    |e| <= (W^2/8) max |U_tt|,
and W^2 U_tt is measured by the second difference of the written fields,
d2U_i = U_i+1 - 2 U_i + U_i-1, so |e| <= E_i = c max|d2U|/8 over the
interval (the larger of its two ends), where c = 2 covers the variation
of U_tt between the point the second difference measures and the rest of
the interval. A rigid force-free fiber moves with a weighted mean of u over
its length, so its centre error obeys d|delta|/dt <= Lambda |delta| + E
with Lambda the largest eigenvalue of the rate of strain D over the
polymer (Gronwall), i.e.
    |delta(t_k)| <= sum_i W E_i exp(Lambda (t_k - t_i)).
E and Lambda are taken over the polymer cells more than one cell from
alpha < 0.5 (where the compared fibers sample), at the written times."""
import os
import re
import sys

import numpy as np

flow, series = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fiberCases"))
from fiberCases import readCloud, times  # noqa: E402

C = 2.0  # the factor on the second difference (above)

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


cc = internal(f"{flow}/0/C")[:, :2]
xs, ys = np.unique(np.round(cc[:, 0], 12)), np.unique(np.round(cc[:, 1], 12))
dx = xs[1] - xs[0]
nx, ny = len(xs), len(ys)
ts = [t for t in times(series) if t in times(flow)]
t0 = ts[0]
ts = ts[1:]
flowTimes = sorted((d for d in os.listdir(flow) if os.path.exists(f"{flow}/{d}/U")), key=float)


def centresOfMass(c):
    x = c["startHinge"] + 0.5*c["length"][:, None]*c["direction"]
    ids = c["fiberId"].astype(int)
    out = {}
    for f in np.unique(ids):
        s = ids == f
        out[f] = (np.sum(c["length"][s, None]*x[s], axis=0)/c["length"][s].sum(), x[s])
    return out


def gasDistance(alpha, pts):
    """Distance of points from the nearest cell centre with alpha < 0.5 (x-y)"""
    gas = cc[alpha < 0.5]
    d = np.sqrt(((pts[:, None, :2] - gas[None, :, :]) ** 2).sum(axis=2))
    return d.min(axis=1)


# Fibers more than 2 cells from alpha = 0.5 at every write, in both runs
keep = None
comA, comB = {}, {}
for t in [t0] + ts:
    alpha = internal(f"{flow}/{t}/alpha.polymer")
    a, b = centresOfMass(readCloud(flow, t)), centresOfMass(readCloud(series, t))
    comA[t], comB[t] = a, b
    far = {f for f in a if f in b and gasDistance(alpha, a[f][1]).min() > 2*dx
           and gasDistance(alpha, b[f][1]).min() > 2*dx}
    keep = far if keep is None else keep & far
keep = sorted(keep)

# E_i per write interval and Lambda, over the polymer more than a cell
# from alpha < 0.5
U = {t: internal(f"{flow}/{t}/U")[:, :2] for t in flowTimes}
alphas = {t: internal(f"{flow}/{t}/alpha.polymer") for t in flowTimes}
inside = {t: gasDistance(alphas[t], cc) > dx for t in flowTimes}
order = np.lexsort((cc[:, 0], cc[:, 1]))  # y-major, x fastest
lam = 0.0
for t in flowTimes:
    if float(t) < float(t0) - 1e-12:
        continue
    u = U[t][order].reshape(ny, nx, 2)
    dudx, dudy = np.gradient(u[..., 0], dx, axis=1), np.gradient(u[..., 0], dx, axis=0)
    dvdx, dvdy = np.gradient(u[..., 1], dx, axis=1), np.gradient(u[..., 1], dx, axis=0)
    # largest eigenvalue of D in the plane: (tr D)/2 + sqrt(((Dxx-Dyy)/2)^2 + Dxy^2)
    eig = 0.5*(dudx + dvdy) + np.sqrt((0.5*(dudx - dvdy))**2 + (0.5*(dudy + dvdx))**2)
    lam = max(lam, eig.reshape(-1)[np.argsort(order)][inside[t]].max())
tf = [float(t) for t in flowTimes]
d2 = {}
for i in range(1, len(flowTimes) - 1):
    m = inside[flowTimes[i]]
    d2[i] = np.linalg.norm(U[flowTimes[i + 1]] - 2*U[flowTimes[i]] + U[flowTimes[i - 1]], axis=1)[m].max()
E = []
for i in range(len(flowTimes) - 1):
    ends = [d2[j] for j in (i, i + 1) if j in d2]
    E.append((tf[i], tf[i + 1] - tf[i], C*max(ends)/8))
print(f"compare.py: {len(keep)} fibers > 2 cells (2 x {dx:.4g} m) from alpha = 0.5 at every write,"
      f" {len(ts)} write times; Lambda {lam:.4g} 1/s, E per interval {min(e[2] for e in E):.3g}"
      f" .. {max(e[2] for e in E):.3g} m/s")
if len(keep) < 5:
    print("FAILED: fewer than 5 fibers to compare")
    sys.exit(1)

worstRatio, rows = 0.0, []
for t in ts:
    tk = float(t)
    bound = sum(W*e*np.exp(lam*(tk - ti)) for ti, W, e in E
                if ti >= float(t0) - 1e-12 and ti < tk - 1e-12)
    dev = max(np.linalg.norm(comA[t][f][0] - comB[t][f][0]) for f in keep)
    moved = max(np.linalg.norm(comA[t][f][0] - comA[t0][f][0]) for f in keep)
    rows.append((tk, dev, bound, moved))
    worstRatio = max(worstRatio, dev/bound)
for tk, dev, bound, moved in rows[::max(1, len(rows)//5)] + [rows[-1]]:
    print(f"  t {tk:.4g}: max |com live - com timeSeries| {dev:.3e} m, bound {bound:.3e} m"
          f" (fibers moved up to {moved:.3e} m)")
print(f"compare.py: largest deviation / bound {worstRatio:.3g}")
sys.exit(0 if worstRatio <= 1 else 1)
