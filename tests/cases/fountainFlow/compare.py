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
interval (the larger of its two ends, the first interval its end only: the
fibers' run starts at its start), where c = 2 covers the variation
of U_tt between the point the second difference measures and the rest of
the interval. A rigid force-free fiber moves with a weighted mean of u over
its length, so its centre error obeys d|delta|/dt <= Lambda |delta| + E
with Lambda the largest eigenvalue of the rate of strain D where it
samples (Gronwall), i.e. over each interval
    |delta(t_i+1)| <= exp(Lambda_i W) (|delta(t_i)| + W E_i).
E_i and Lambda_i are the largest over the cells the compared fibers
sample (within 1.5 cells of their hinges and segment centres at t_i or
t_i+1: the cell and its interpolation stencil), from the written fields at
both ends of the interval."""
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
# The flow's written times from the one before the fibers' start (the
# second difference at the start needs it; t = 0 is the state at rest)
flowTimes = sorted((d for d in os.listdir(flow) if os.path.exists(f"{flow}/{d}/U")
                    and float(d) > 0), key=float)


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

# Per write interval [t_i, t_i+1]: E_i and Lambda_i over the cells the
# compared fibers sample (their cells and stencil neighbours at t_i or
# t_i+1, the live run's), at both written ends
U = {t: internal(f"{flow}/{t}/U")[:, :2] for t in flowTimes}
order = np.lexsort((np.round(cc[:, 0], 10), np.round(cc[:, 1], 10)))  # y-major, x fastest (rounded: the centres carry roundoff)
back = np.argsort(order)


def strainEig(t):
    """Largest eigenvalue of the rate of strain in the plane, per cell"""
    u = U[t][order].reshape(ny, nx, 2)
    dudx, dudy = np.gradient(u[..., 0], dx, axis=1), np.gradient(u[..., 0], dx, axis=0)
    dvdx, dvdy = np.gradient(u[..., 1], dx, axis=1), np.gradient(u[..., 1], dx, axis=0)
    eig = 0.5*(dudx + dvdy) + np.sqrt((0.5*(dudx - dvdy))**2 + (0.5*(dudy + dvdx))**2)
    return eig.reshape(-1)[back]


reach = 1.5*dx   # a cell and the neighbours of its interpolation stencil


def region(ta, tb):
    """Cells within 1.5 cells of a segment centre or hinge of a compared
    fiber at ta or tb (live run)"""
    pts = []
    for t in (ta, tb):
        c = readCloud(flow, t)
        m = np.isin(c["fiberId"].astype(int), keep)
        x0 = c["startHinge"][m]
        x1 = x0 + c["length"][m, None]*c["direction"][m]
        pts += [x0[:, :2], 0.5*(x0 + x1)[:, :2], x1[:, :2]]
    pts = np.vstack(pts)
    d = np.sqrt(((cc[:, None, :2] - pts[None, :, :])**2).sum(axis=2)).min(axis=1)
    return d < reach


fi = [t for t in flowTimes if float(t) >= float(t0) - 1e-12]
idx = {t: flowTimes.index(t) for t in fi}
intervals = []
for ta, tb in zip(fi[:-1], fi[1:]):
    m = region(ta, tb)
    d2 = []
    for t in (ta, tb):
        k = idx[t]
        # second differences within the fibers' run (t >= t0 + W: the one
        # at t0 would reach back to the flow before the fibers started)
        if float(t) > float(t0) + 1e-12 and k < len(flowTimes) - 1:
            d2.append(np.linalg.norm(U[flowTimes[k + 1]] - 2*U[t] + U[flowTimes[k - 1]],
                                     axis=1)[m].max())
    E = C*max(d2)/8
    lam = max(strainEig(ta)[m].max(), strainEig(tb)[m].max(), 0.0)
    intervals.append((float(ta), float(tb), E, lam))
print(f"compare.py: {len(keep)} fibers > 2 cells (2 x {dx:.4g} m) from alpha = 0.5 at every write,"
      f" {len(ts)} write times; per interval over the cells within {reach:.3g} m of them:"
      f" E {min(v[2] for v in intervals):.3g} .. {max(v[2] for v in intervals):.3g} m/s,"
      f" Lambda {min(v[3] for v in intervals):.3g} .. {max(v[3] for v in intervals):.3g} 1/s")
if len(keep) < 5:
    print("FAILED: fewer than 5 fibers to compare")
    sys.exit(1)

# Gronwall over the intervals: delta_i+1 <= exp(Lambda_i W) (delta_i + W E_i)
boundAt, b = {}, 0.0
for ta, tb, E, lam in intervals:
    b = np.exp(lam*(tb - ta))*(b + (tb - ta)*E)
    boundAt[round(tb, 12)] = b

worstRatio, rows = 0.0, []
for t in ts:
    tk = float(t)
    bound = boundAt[round(tk, 12)]
    dev = max(np.linalg.norm(comA[t][f][0] - comB[t][f][0]) for f in keep)
    moved = max(np.linalg.norm(comA[t][f][0] - comA[t0][f][0]) for f in keep)
    rows.append((tk, dev, bound, moved))
    worstRatio = max(worstRatio, dev/bound)
for tk, dev, bound, moved in rows[::max(1, len(rows)//5)] + [rows[-1]]:
    print(f"  t {tk:.4g}: max |com live - com timeSeries| {dev:.3e} m, bound {bound:.3e} m"
          f" (fibers moved up to {moved:.3e} m)")
print(f"compare.py: largest deviation / bound {worstRatio:.3g}")
sys.exit(0 if worstRatio <= 1 else 1)
