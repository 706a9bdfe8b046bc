#!/usr/bin/python3
"""Breakage: total fiber length conserved exactly (every segment length is
unchanged by a split, written with 17 digits), more fibers at the end, new
unique ids with segment indices 0..N-1, pieces of a fresh split marked as a
family (status 1), and no enormous velocity from the touching new ends
(|v| below 3 m/s: the flow speed is below 1.5 m/s where the fiber is).
The angle (issue 10): every cut of breakage.csv past theta_crit = 2 sigmaU
l_h/(E d) recomputed from the case's values, no hinge above it at any
write, and the fibers shorter on average."""
import csv
import glob
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import readCloud, readField, times

case = sys.argv[1]
failures = []
ts = times(case)[1:]          # time 0 is fiberSeed's (binary)
L0 = 2.0
sawFamily = False
for t in ts:
    c = readCloud(case, t)
    L = np.sort(c["length"]).sum()
    if L != L0:
        failures.append(f"time {t}: total length {L!r} != {L0!r}")
    ids = c["fiberId"].astype(int)
    for i in set(ids):
        idx = np.sort(c["segmentIndex"][ids == i].astype(int))
        if not np.array_equal(idx, np.arange(len(idx))):
            failures.append(f"time {t}: fiber {i} segment indices {idx}")
    sawFamily |= bool((c["status"] == 1).any())
    v = readField(f"{case}/{t}/lagrangian/fiberCloud/v")
    if np.abs(v).max() > 3:
        failures.append(f"time {t}: |v| up to {np.abs(v).max():.3g} m/s")
last = readCloud(case, ts[-1])
nF = len(set(last["fiberId"].astype(int)))
lengths = last["length"]
print(f"breakage: {nF} fibers at t = {ts[-1]}, total length {lengths.sum()!r} "
      f"(exact: {lengths.sum() == L0}), ids {sorted(set(last['fiberId'].astype(int)))}")
if nF < 2:
    failures.append(f"no breakage: {nF} fiber(s) at the end")
if lengths.sum() != L0:
    failures.append(f"final total length {lengths.sum()!r} != {L0!r}")
if min(set(last["fiberId"].astype(int))) < 1:
    failures.append("a piece kept the parent id 0")
if not sawFamily:
    failures.append("no segment with status 1 (split family) at any write time")

# The angle, at the case level (issue 10): theta_crit = 2 sigmaU l_h/(E d)
# with this case's sigmaU 20 Pa, E 1e3 Pa, d 0.1 m and l_h the mean of the
# two segments at the hinge (all 0.5 m here: 0.2 rad). Every cut in the
# event log had passed it; at every write (after that step's breakage
# check: breakagePeriod 1) no hinge is above it. The angles are recomputed
# from the written directions, acos(p_{i-1}.p_i), to 1e-12 rad (acos near 0
# loses half the digits: sqrt(2 eps) = 2e-8 rad at most for p's exact to
# eps; the hinges here sit at 0.2 rad, where acos keeps about eps/sin 0.2)
sigmaU, E, d = 20.0, 1e3, 0.1
rows = []
for path in glob.glob(f"{case}/postProcessing/fiberCloud/*/breakage.csv"):
    with open(path) as fh:
        rows += list(csv.DictReader(fh))
if len(rows) != nF - 1:
    failures.append(f"{len(rows)} cuts in breakage.csv, but {nF} fibers from one")
for r in rows:
    tc = 2 * sigmaU * 0.5 / (E * d)
    if abs(float(r["thetaCrit"]) - tc) > 1e-12 or not float(r["theta"]) > tc:
        failures.append(f"cut {r}: theta_crit {tc} recomputed; theta must exceed it")
worstAbove = -np.inf
for t in ts:
    c = readCloud(case, t)
    ids, idx = c["fiberId"].astype(int), c["segmentIndex"].astype(int)
    p, l = c["direction"], c["length"]
    for i in set(ids):
        k = np.where(ids == i)[0]
        k = k[np.argsort(idx[k])]
        for a0, a1 in zip(k[:-1], k[1:]):
            th = np.arccos(np.clip(p[a0] @ p[a1], -1, 1))
            tc = 2 * sigmaU * 0.5 * (l[a0] + l[a1]) / (E * d)
            worstAbove = max(worstAbove, th - tc)
            if th > tc + 1e-12:
                failures.append(f"time {t}: fiber {i} keeps a hinge at {th:.6g} rad > theta_crit {tc:.6g}")
L = np.array([c["length"][c["fiberId"] == i].sum() for i in set(c["fiberId"])])
print(f"breakage: {len(rows)} cuts logged, theta - theta_crit at the cuts "
      f"{min(float(r['theta']) for r in rows) - 0.2 if rows else float('nan'):.3g} or more; "
      f"largest remaining hinge theta - theta_crit {worstAbove:.3g} rad; "
      f"mean fiber length {L0:.3g} -> {L.mean():.3g} m")
if not L.mean() < L0:
    failures.append("the length distribution did not shift to shorter fibers")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
