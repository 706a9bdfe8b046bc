#!/usr/bin/python3
"""contactBreakage checks, from the written clouds (every 10 steps) and the
breakage event log.

Speed bound (docs/model.md "Velocity bound for a per-step guard"): the
velocity of a segment relative to the local flow stays within
    |v_q - u(x_q)| <= k (U_ref + gdot_ref L),   k = 2,
at both ends of every segment (v: the start-hinge velocity of the last step,
v + w x (l p) at the end hinge), with U_ref = gdot Y = 1.5 the largest |u| in
the box, gdot_ref = gdot = 1 and L = 3 the longest fiber: 9.0. A contact
first evaluated at full overlap (the cut ends of a split, h = -2, F = Aev
e^{20}) moves its segments at ~1e7 and more.

Jump bound: a segment that obeys the speed bound moves at most
dt (U_ref + 9.0) = 0.0525 = 0.0175 L per step (dt 0.005); over a write
interval of 10 steps its centre (minimum image across the periodic faces)
must not move more than 10 x 0.0525.

No segment parked (status 3: beyond a wall; 2: beyond an outlet, there is
none), the segments' lengths unchanged as a multiset (the box is closed:
periodic in x and z, walls in y; no fiber leaves), breakage log lines ==
broken hinges in the log, theta > thetaCrit for each, thetaCrit within
2 sigmaU l_h/(E d) for l_h in [0.4, 0.6], each child present at the next
write unless cut again before it, and cuts across the periodic faces."""
import os
import re
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import readField, times

case = sys.argv[1]
failures = []
gdot, X, Y, Z, Lmax, k, dt, nWrite = 1.0, 2.0, 1.5, 1.0, 3.0, 2.0, 0.005, 10
Uref = gdot*Y
bound = k*(Uref + gdot*Lmax)
jumpBound = nWrite*dt*(Uref + bound)
box = np.array([2*X, np.inf, 2*Z])


def flow(x):
    u = np.zeros_like(x)
    u[:, 0] = gdot*x[:, 1]
    return u


ts = times(case)[1:]                 # time 0 is fiberSeed's (binary)
clouds = {}
worst, worstJump, L0 = 0.0, 0.0, None
for t in ts:
    d = f"{case}/{t}/lagrangian/fiberCloud"
    c = {n: readField(f"{d}/{n}") for n in
         ["fiberId", "segmentIndex", "direction", "length", "startHinge",
          "status", "v", "w"]}
    clouds[t] = c
    x0, p, l = c["startHinge"], c["direction"], c["length"]
    x1 = x0 + l[:, None]*p
    v1 = c["v"] + np.cross(c["w"], l[:, None]*p)
    rel = np.maximum(np.linalg.norm(c["v"] - flow(x0), axis=1),
                     np.linalg.norm(v1 - flow(x1), axis=1))
    worst = max(worst, rel.max())
    if rel.max() > bound:
        i = rel.argmax()
        failures.append(f"time {t}: |v - u| {rel.max():.3g} > {bound} (fiber "
                        f"{int(c['fiberId'][i])} segment {int(c['segmentIndex'][i])})")
    st = c["status"].astype(int)
    if (st >= 2).any():
        failures.append(f"time {t}: {np.sum(st == 3)} segments parked beyond a "
                        f"wall, {np.sum(st == 2)} beyond an outlet")
    Ls = np.sort(l).sum()
    L0 = Ls if L0 is None else L0
    if Ls != L0 or len(l) != len(clouds[ts[0]]["length"]):
        failures.append(f"time {t}: total length {Ls!r} != {L0!r} "
                        f"({len(l)} segments)")

# Jumps between consecutive writes, segments of fibers not cut in between
for t0, t1 in zip(ts[:-1], ts[1:]):
    a, b = clouds[t0], clouds[t1]

    def centres(c):
        key = c["fiberId"].astype(np.int64)*1000 + c["segmentIndex"].astype(np.int64)
        return dict(zip(key, c["startHinge"] + 0.5*c["length"][:, None]*c["direction"]))
    ca, cb = centres(a), centres(b)
    common = set(ca) & set(cb)
    if not common:
        continue
    dx = np.array([cb[s] - ca[s] for s in common])
    for j in (0, 2):
        dx[:, j] -= box[j]*np.round(dx[:, j]/box[j])
    jump = np.linalg.norm(dx, axis=1).max()
    worstJump = max(worstJump, jump)
    if jump > jumpBound:
        failures.append(f"{t0} -> {t1}: a segment centre moved {jump:.3g} "
                        f"> {jumpBound:.3g} in {nWrite} steps")

# The breakage event log against the progress line
log = open(f"{case}/log.fiberFoam").read()
broken = [int(m) for m in re.findall(r"broken hinges (\d+)", log)]
walls = [int(m) for m in re.findall(r"\(\+ (\d+) wall\)", log)]
nBroken = broken[-1] if broken else 0
csv = f"{case}/postProcessing/fiberCloud/0/breakage.csv"
rows = []
if not os.path.exists(csv):
    failures.append(f"no breakage log {csv}")
else:
    with open(csv) as f:
        header = f.readline().strip()
        rows = [line.strip().split(",") for line in f if line.strip()]
    if header != "time,parentId,childId0,childId1,hinge,theta,thetaCrit,x,y,z":
        failures.append(f"breakage.csv header: {header}")
if len(rows) != nBroken:
    failures.append(f"breakage.csv has {len(rows)} cuts, the log {nBroken} broken hinges")
tw = np.array([float(t) for t in ts])
parents = set(int(r[1]) for r in rows)
nAcross, nChecked = 0, 0
for r in rows:
    t, parent, c0, c1, hinge = float(r[0]), int(r[1]), int(r[2]), int(r[3]), int(r[4])
    theta, crit = float(r[5]), float(r[6])
    x = np.array([float(v) for v in r[7:10]])
    if not theta > crit:
        failures.append(f"cut {r}: theta {theta!r} <= thetaCrit {crit!r}")
    if not (2*6*0.4/(300*0.1) - 1e-12 <= crit <= 2*6*0.6/(300*0.1) + 1e-12):
        failures.append(f"cut {r}: thetaCrit {crit} outside [0.16, 0.24]")
    if not 1 <= hinge <= 4 or parent in (c0, c1) or c0 == c1:
        failures.append(f"cut {r}: hinge or ids")
    nAcross += bool(abs(x[0]) > X or abs(x[2]) > Z)
    # each child is a fiber of the next write, unless cut again before it
    later = tw[tw >= t - 1e-12]
    if later.size:
        tn = ts[int(np.argmin(np.abs(tw - later.min())))]
        have = set(clouds[tn]["fiberId"].astype(int))
        for ch in (c0, c1):
            if ch not in have and ch not in parents:
                failures.append(f"cut {r}: child {ch} not in the cloud at {tn}")
            nChecked += ch in have

print(f"contactBreakage: {len(ts)} writes, max |v - u| {worst:.3g} (bound {bound}), "
      f"largest centre move per write interval {worstJump:.3g} (bound {jumpBound:.3g}, "
      f"{jumpBound/nWrite/Lmax:.4f} L per step), {nBroken} broken hinges, "
      f"{len(rows)} log lines, {nAcross} cuts beyond the periodic faces, "
      f"{nChecked} children found, wall contacts up to {max(walls) if walls else 0}")
if nBroken < 100:
    failures.append(f"only {nBroken} broken hinges (the case needs many)")
if nAcross < 5:
    failures.append(f"only {nAcross} cuts beyond the periodic faces")
if not walls or max(walls) == 0:
    failures.append("no wall contact in the progress lines")
if not re.search(r"contacts [1-9]", log):
    failures.append("no fiber contact in the progress lines")
for f in failures[:20]:
    print("FAILED:", f)
if len(failures) > 20:
    print(f"FAILED: ... and {len(failures) - 20} more")
sys.exit(1 if failures else 0)
