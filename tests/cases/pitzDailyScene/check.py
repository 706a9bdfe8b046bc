#!/usr/bin/python3
"""Invariants of the pitzDaily scene at every written time (issue 9, "Must
show"): OpenFOAM's pitzDaily with contacts, friction, walls and breakage
on its one-cell-thick mesh. Arguments: the fiber case, the fiberCases
module's directory.

- every direction in the plane: |p_z| <= 1e-12 (the planar mode keeps
  p_z = 0 exactly; 1e-12 is the issue's bound);
- every chain closed: |x_i + l_i p_i - x_{i+1}| <= tolX, x_i the written
  startHinge. tolX = 1e-12 m: each step the cloud rebuilds every chain
  from its first hinge and tracks each centre to its target, so a gap is
  the round-off of a few operations on coordinates |x| <= 0.3 m and of
  the barycentric tracking (some 10 eps |x| = 7e-16 m per tet crossed);
  1e-12 m is over a thousand times that, and 1e-9 of a segment (0.4-1 mm),
  far below a chain that comes apart (issue 9: gaps of 1.6 mm);
- segment ids 0..n-1 per fiber, and the fiber count only grows by breaks:
  fibers now = fibers seeded + cuts (breakage.csv) - fibers that left;
- total length conserved: the sum of the segment lengths plus what left
  through outlets (crossings CSV) equals the seeded length to the round-off
  of the sums (n eps L);
- nothing parked beyond a wall (status <= 1);
- speeds bounded by the flow: |v| <= U_ref + gdot_ref L_max / 2 and |w| <=
  gdot_ref, with U_ref and gdot_ref the largest |u| and shear rate the
  guard sampled at the start (its log line). A fiber that turns at most
  at the flow's rate, |w| <= gdot (Jeffery: |dphi/dt| <= gdot rp^2/(rp^2+1)),
  moves a segment centre at most gdot L/2 faster than the flow at the
  fiber's centre; issue 9's blow-up reached 3e5 m/s and 1.6e9 rad/s in
  this flow (U_ref 10 m/s);
- no two fibers cross (pieces of one broken fiber that are still a family
  excepted): the axes of segments of different fibers stay more
  than 2a - delta10 apart, delta10 the overlap of the contact law under
  ten times its force scale Aev (log line "overlap at 10 Aev");
- every cut in breakage.csv broke a hinge past its critical angle, and
  cuts, fiber-fiber contacts and wall contacts all took place."""
import csv
import glob
import re
import sys

import numpy as np

case = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from fiberCases import readCloud, readField, times, segDist  # noqa: E402

tolP, tolX = 1e-12, 1e-12
log = open(f"{case}/log.fiberFoam").read()
m = re.search(r"guard: U_ref (\S+) m/s, shear rate ref (\S+) 1/s", log)
Uref, gref = float(m.group(1)), float(m.group(2))
delta10 = float(re.search(r"overlap at 10 Aev: (\S+) m", log).group(1))
failures = []

cuts = []
for path in glob.glob(f"{case}/postProcessing/fiberCloud/*/breakage.csv"):
    with open(path) as f:
        cuts += [(float(r["time"]), float(r["theta"]), float(r["thetaCrit"]))
                 for r in csv.DictReader(f)]
left = []  # (time, length) of the fibers removed at outlets
for path in glob.glob(f"{case}/postProcessing/fiberCloud/*/crossings_outlet.csv"):
    with open(path) as f:
        left += [(float(r["time"]), float(r["contourLength"])) for r in csv.DictReader(f)]
for t, th, thc in cuts:
    if not th > thc:
        failures.append(f"cut at time {t}: theta {th} not beyond theta_crit {thc}")

ts = times(case)
first = readCloud(case, ts[0])
L0 = first["length"].sum()
n0 = len(set(first["fiberId"].astype(int)))
Lmax = max(np.bincount(first["fiberId"].astype(int), weights=first["length"]))
a = 0.5 * first["diameter"].max()
vBound, wBound = Uref + 0.5 * gref * Lmax, gref
worst = {"pz": 0.0, "gap": 0.0, "dL": 0.0, "v": 0.0, "w": 0.0, "axis": np.inf}


def closestAxes(c):
    """smallest axis distance of segments of different fibers, except pieces
    of one broken fiber that have not separated yet (same family: the
    contact law excludes those pairs, which meet at the cut)"""
    ids, x, p, l = c["fiberId"].astype(int), c["startHinge"], c["direction"], c["length"]
    fam = np.where(c["family"] >= 0, c["family"], -1 - ids)
    mid = x + 0.5 * l[:, None] * p
    best = np.inf
    for i in range(len(ids)):
        near = np.where((ids[i + 1:] != ids[i]) & (fam[i + 1:] != fam[i])
                        & (np.linalg.norm(mid[i + 1:] - mid[i], axis=1)
                           < 0.5 * (l[i] + l[i + 1:]) + 2 * a))[0] + i + 1
        for j in near:
            best = min(best, segDist(x[i], p[i], l[i], x[j], p[j], l[j]))
    return best


for t in ts[1:]:
    c = readCloud(case, t)
    d = f"{case}/{t}/lagrangian/fiberCloud"
    v, w = readField(f"{d}/v"), readField(f"{d}/w")
    p, l, x = c["direction"], c["length"], c["startHinge"]
    ids, idx = c["fiberId"].astype(int), c["segmentIndex"].astype(int)
    gap = 0.0
    for f in set(ids):
        k = np.where(ids == f)[0]
        k = k[np.argsort(idx[k])]
        if (idx[k] != np.arange(len(k))).any():
            failures.append(f"time {t}: fiber {f} has segments {idx[k]}")
            continue
        if len(k) > 1:
            e = x[k[:-1]] + l[k[:-1], None] * p[k[:-1]] - x[k[1:]]
            gap = max(gap, np.linalg.norm(e, axis=1).max())
    tf = float(t)
    nCuts = sum(1 for tc, _, _ in cuts if tc <= tf * (1 + 1e-12))
    gone = [ln for tc, ln in left if tc <= tf * (1 + 1e-12)]
    nNow = len(set(ids))
    if nNow != n0 + nCuts - len(gone):
        failures.append(f"time {t}: {nNow} fibers, not {n0} + {nCuts} cuts - {len(gone)} left")
    dL = abs(l.sum() + sum(gone) - L0) / L0
    worst["pz"] = max(worst["pz"], np.abs(p[:, 2]).max())
    worst["gap"] = max(worst["gap"], gap)
    worst["dL"] = max(worst["dL"], dL)
    worst["v"] = max(worst["v"], np.linalg.norm(v, axis=1).max())
    worst["w"] = max(worst["w"], np.linalg.norm(w, axis=1).max())
    worst["axis"] = min(worst["axis"], closestAxes(c))
    if np.abs(p[:, 2]).max() > tolP:
        failures.append(f"time {t}: |p_z| {np.abs(p[:, 2]).max():.3g} > {tolP:g}")
    if gap > tolX:
        failures.append(f"time {t}: chain gap {gap:.3g} m > {tolX:g} m")
    if dL > 2 * (len(l) + len(gone) + 1) * np.finfo(float).eps:
        failures.append(f"time {t}: total length changed by {dL:.3g} of the seeded")
    if (c["status"] > 1).any():
        failures.append(f"time {t}: {(c['status'] > 1).sum()} segments parked beyond a wall")
if worst["v"] > vBound:
    failures.append(f"a segment at {worst['v']:.4g} m/s > U_ref + gdot_ref L/2 = {vBound:.4g} m/s")
if worst["w"] > wBound:
    failures.append(f"a segment turns at {worst['w']:.4g} rad/s > gdot_ref = {wBound:.4g} 1/s")
if worst["axis"] < 2 * a - delta10:
    failures.append(f"two fibers' axes {worst['axis']:.3g} m apart < 2a - delta10 = {2 * a - delta10:.3g} m")
contacts = [int(n) for n in re.findall(r"contacts (\d+) \(", log)]
walls = [int(n) for n in re.findall(r"\(\+ (\d+) wall\)", log)]
print(f"pitzDailyScene: {len(ts) - 1} writes, {n0} fibers seeded, {len(cuts)} cuts, "
      f"{len(left)} left through outlets; max |p_z| {worst['pz']:.3g}, max chain gap "
      f"{worst['gap']:.3g} m, length drift {worst['dL']:.3g}; max |v| {worst['v']:.4g} m/s "
      f"(bound {vBound:.4g}), max |w| {worst['w']:.4g} rad/s (bound {wBound:.4g}); closest "
      f"axes {worst['axis']:.4g} m (2a {2 * a:.3g}, bound {2 * a - delta10:.3g}); contacts up "
      f"to {max(contacts, default=0)} + {max(walls, default=0)} wall")
if not cuts or max(contacts, default=0) == 0 or max(walls, default=0) == 0:
    failures.append("no cut, no fiber-fiber contact or no wall contact (the scene needs all three)")
for f in failures[:20]:
    print("FAILED:", f)
if len(failures) > 20:
    print(f"FAILED: ... {len(failures) - 20} more")
sys.exit(1 if failures else 0)
