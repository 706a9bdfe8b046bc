#!/usr/bin/python3
"""Invariants of the 2-D contact case at every written time (argument 3:
the variant, for the messages):
- every direction in the plane: |p_z| <= 1e-12 (planar mode: exactly 0);
- every centre in the mid-plane z0 = 0.25: |c_z - z0| <= tolX (variant
  "tilted": all centres of a fiber in one plane within tolX, that plane
  within 0.5 a of z0, and the log says once that the seeded
  directions were projected);
- every chain closed: |x_i + l_i p_i - x_{i+1}| <= tolX, x_i the written
  startHinge = c_i - (l_i/2) p_i of the particle;
- total length and the fibers conserved, nothing parked (status <= 1);
- no two fibers cross: the axes of segments of different fibers stay
  more than 0.1 a apart (a crossing axis pair is at 0), at every write (in
  the "crossing" variant, seeded with two crossed pairs, from the first
  write after the start on: the pairs must have been pushed apart in the
  plane and stay apart);
- contacts and wall contacts took place (log.fiberFoam).

tolX: the chain solve's residualTol (1e-10, a relative velocity residual)
never reaches the positions: each step the cloud rebuilds every chain from
its first hinge, x_{i+1} = x_i + l_i p_i, and tracks each particle to
c_i = x_i + (l_i/2) p_i. A gap is therefore the round-off of those centres:
a few operations on coordinates |x| <= 1.2 m (eps |x| = 2.7e-16 m each) and
OpenFOAM's barycentric tracking to them (a solve per tet crossed, each
within some 10 eps |x| of the target). tolX = 1e-12 m is about 4000
eps |x|: above any such round-off, and 1e-10 of the segment length, far
below the gaps of a chain that comes apart (issue 9: up to 1.6 mm on
segments of 0.4-1 mm)."""
import re
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import readCloud, times, segDist

case, variant = sys.argv[1], sys.argv[3]
z0, tolP, tolX = 0.25, 1e-12, 1e-12
failures = []
ts = times(case)
first = readCloud(case, ts[0])
L0 = first["length"].sum()
nFibers0 = len(set(first["fiberId"].astype(int)))
worst = {"pz": 0.0, "cz": 0.0, "gap": 0.0, "dL": 0.0, "axis": np.inf}
a = 0.5 * first["diameter"].max()


def closestAxes(c):
    """smallest axis distance of segments of different fibers"""
    ids, x, p, l = c["fiberId"].astype(int), c["startHinge"], c["direction"], c["length"]
    mid = x + 0.5 * l[:, None] * p
    best = np.inf
    for i in range(len(ids)):
        near = np.where((ids[i + 1:] != ids[i])
                        & (np.linalg.norm(mid[i + 1:] - mid[i], axis=1) < l[i] + l.max()))[0] + i + 1
        for j in near:
            best = min(best, segDist(x[i], p[i], l[i], x[j], p[j], l[j]))
    return best



for t in ts[1:]:
    c = readCloud(case, t)
    p, l, x = c["direction"], c["length"], c["startHinge"]
    ids, idx = c["fiberId"].astype(int), c["segmentIndex"].astype(int)
    pz = np.abs(p[:, 2]).max()
    czs = x[:, 2] + 0.5 * l * p[:, 2]
    cz = np.abs(czs - z0).max()
    gap = 0.0
    for f in set(ids):
        k = np.where(ids == f)[0]
        k = k[np.argsort(idx[k])]
        if variant == "tilted":
            spread = czs[k].max() - czs[k].min()
            if spread > tolX or abs(czs[k[0]] - z0) > 0.5 * a:
                failures.append(f"time {t}: fiber {f}: centres z {czs[k]}")
            cz = 0.0
        if (idx[k] != np.arange(len(k))).any():
            failures.append(f"time {t}: fiber {f} has segments {idx[k]}")
            continue
        if len(k) > 1:
            e = x[k[:-1]] + l[k[:-1], None] * p[k[:-1]] - x[k[1:]]
            gap = max(gap, np.linalg.norm(e, axis=1).max())
    dL = abs(l.sum() - L0) / L0
    worst["pz"] = max(worst["pz"], pz)
    worst["cz"] = max(worst["cz"], cz)
    worst["gap"] = max(worst["gap"], gap)
    worst["dL"] = max(worst["dL"], dL)
    if pz > tolP:
        failures.append(f"time {t}: |p_z| {pz:.3g} > {tolP:g}")
    if cz > tolX:
        failures.append(f"time {t}: centre |z - z0| {cz:.3g} > {tolX:g} m")
    if gap > tolX:
        failures.append(f"time {t}: chain gap {gap:.3g} > {tolX:g} m")
    if dL > 1e-14 or len(set(ids)) != nFibers0:
        failures.append(f"time {t}: {len(set(ids))} fibers (of {nFibers0}), "
                        f"length changed by {dL:.3g}")
    axis = closestAxes(c)
    worst["axis"] = min(worst["axis"], axis)
    if axis < 0.1 * a:
        failures.append(f"time {t}: two fibers cross (axes {axis / a:.3g} a apart)")
    if (c["status"] > 1).any():
        failures.append(f"time {t}: {(c['status'] > 1).sum()} segments parked")
log = open(f"{case}/log.fiberFoam").read()
nProjected = len(re.findall(r"projected into the plane", log))
if nProjected != (1 if variant == "tilted" else 0):
    failures.append(f"the log says {nProjected} times that directions were projected")
contacts = [int(m) for m in re.findall(r"contacts (\d+)", log)]
walls = [int(m) for m in re.findall(r"\+ (\d+) wall", log)]
print(f"twoDContact {variant}: {len(ts) - 1} times, {nFibers0} fibers, "
      f"max |p_z| {worst['pz']:.3g}, max |c_z - z0| {worst['cz']:.3g} m, "
      f"max chain gap {worst['gap']:.3g} m, length drift {worst['dL']:.3g}, "
      f"closest axes {worst['axis'] / a:.3g} a, "
      f"contacts up to {max(contacts, default=0)} + {max(walls, default=0)} wall")
if max(contacts, default=0) == 0 or max(walls, default=0) == 0:
    failures.append("no fiber-fiber or no wall contact in the log (the test needs both)")
for f in failures[:20]:
    print("FAILED:", f)
if len(failures) > 20:
    print(f"FAILED: ... {len(failures) - 20} more")
sys.exit(1 if failures else 0)
