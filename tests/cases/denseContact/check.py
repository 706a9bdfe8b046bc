#!/usr/bin/python3
"""Dense contact cell (setup.py): at every write time
  - no pair of segment axes (not hinge neighbours; across the cyclic x pair
    by the nearer image) closer than 2a - delta_b, and no axis point deeper
    than delta_b inside a wall plane (|y|, |z| <= h - a + delta_b);
  - segment count and total length as at the start;
  - the run brought fibers inside the cut-off (else it tests nothing);
and in the log no per-step guard violation.

The bound delta_b: the overlap of the force law at the guard's load bound
F_b = 10 (3 pi/2) eta gdot L^2 (docs/core-contact.md section 9; the largest
pair load measured at 16 % in the benchmark is 11.6 eta gdot L^2 at
gdot dt = 0.01 and 14 at 0.02, a third of F_b): delta_b = (a/Bev) ln(F_b/Aev + exp(-Bev hc)) with the default
Aev = eta gdot L^2, i.e. 0.1 a ln(47.1) = 0.385 a. The implicit step may
overshoot the steady overlap during the approach by one step's closing at
the law's slope; the bound holds that too (it is what is tested).
    check.py <case> <fiberCases dir>"""
import math
import re
import sys

import numpy as np

case, lib = sys.argv[1:3]
sys.path.insert(0, lib)
from fiberCases import readCloud, times

L, D, NSEG, N, lx, ly, lz = open(f"{case}/params").read().split()
L, D, lx, ly, lz = map(float, (L, D, lx, ly, lz))
NSEG, N = int(NSEG), int(N)
a, Bev, hc = D / 2, 10.0, math.log(1e3) / 10.0
eta, gdot = 12.2, 0.5
Aev = eta * gdot * L * L
Fb = 10 * 1.5 * math.pi * eta * gdot * L * L
delta = (a / Bev) * math.log(Fb / Aev + math.exp(-Bev * hc))


def closest(x0, d0, x1, d1):
    """Closest distances of segment axes x0 + s d0, x1 + t d1 (rows)"""
    r = x0 - x1
    A = (d0 * d0).sum(1)
    E = (d1 * d1).sum(1)
    F = (d1 * r).sum(1)
    C = (d0 * r).sum(1)
    B = (d0 * d1).sum(1)
    den = A * E - B * B
    par = den <= 1e-14 * A * E
    s = np.where(par, 0.0, np.clip((B * F - C * E) / np.where(par, 1, den), 0, 1))
    t = (B * s + F) / E
    lo, hi = t < 0, t > 1
    s = np.where(lo, np.clip(-C / A, 0, 1), np.where(hi, np.clip((B - C) / A, 0, 1), s))
    t = np.clip(t, 0, 1)
    return np.linalg.norm(x0 + d0 * s[:, None] - x1 - d1 * t[:, None], axis=1)


failures = []
ts = times(case)
c0 = readCloud(case, ts[0])
n0, len0 = len(c0["length"]), c0["length"].sum()
dmin, tmin, wmin = np.inf, None, np.inf
for t in ts:
    c = readCloud(case, t)
    x, p, l = c["startHinge"], c["direction"], c["length"]
    fid, si = c["fiberId"].astype(int), c["segmentIndex"].astype(int)
    if len(l) != n0 or abs(l.sum() - len0) > 1e-9 * len0:
        failures.append(f"time {t}: {len(l)} segments of total length {l.sum()}"
                        f" (start: {n0}, {len0})")
    dvec = p * l[:, None]
    cen = x + 0.5 * dvec
    i, j = np.triu_indices(len(l), 1)
    keep = ~((fid[i] == fid[j]) & (np.abs(si[i] - si[j]) <= 1))
    i, j = i[keep], j[keep]
    sep = cen[j] - cen[i]
    shift = -lx * np.round(sep[:, 0] / lx)       # nearer image along x
    near = np.linalg.norm(sep + np.outer(shift, [1, 0, 0]), axis=1) \
        < 0.5 * (l[i] + l[j]) + 3 * a
    i, j, shift = i[near], j[near], shift[near]
    xj = x[j] + np.outer(shift, [1, 0, 0])
    if len(i):
        d = closest(x[i], dvec[i], xj, dvec[j])
        k = d.argmin()
        if d[k] < dmin:
            dmin, tmin = d[k], t
    ends = np.vstack((x, x + dvec))
    # Depth of an axis end inside a wall plane (a gap of a: touching)
    depth = np.maximum(np.abs(ends[:, 1]) - (ly / 2 - a), np.abs(ends[:, 2]) - (lz / 2 - a))
    wmin = min(wmin, -depth.max())
    if (c["status"] >= 2).any():
        failures.append(f"time {t}: a segment parked beyond a wall (status >= 2)")

log = open(f"{case}/log.fiberFoam").read()
viol = re.findall(r"Cloud \S+ \(\d+\): ([^\n]*)", log)
loads = re.findall(r"largest pair load so far \S+ N \((\S+) Aev, (\S+) eta shearRateRef"
                   r" L\^2\), overlap \S+ m \((\S+) a\)", log)
print(f"denseContact: {len(ts)} writes; closest axes {dmin / a:.4f} a at t = {tmin};"
      f" deepest wall gap {wmin / a:+.4f} a; bound 2a - delta_b = {2 - delta / a:.4f} a"
      f" (delta_b = {delta / a:.3f} a at F_b = {Fb / Aev:.1f} Aev); largest pair load"
      f" {loads[-1][1] if loads else '-'} eta gdot L^2 (overlap {loads[-1][2] if loads else '-'} a)")
if viol:
    failures.append(f"{len(viol)} guard violations, first: {viol[0]}")
if dmin < 2 * a - delta:
    failures.append(f"pair overlap {2 - dmin / a:.4f} a beyond the bound {delta / a:.4f} a")
if wmin < -delta:
    failures.append(f"wall overlap {-wmin / a:.4f} a beyond the bound {delta / a:.4f} a")
if dmin > (2 + hc) * a:
    failures.append(f"no contact: closest axes {dmin / a} a beyond the cut-off")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
