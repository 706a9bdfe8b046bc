#!/usr/bin/python3
"""Breakage: total fiber length conserved exactly (every segment length is
unchanged by a split, written with 17 digits), more fibers at the end, new
unique ids with segment indices 0..N-1, pieces of a fresh split marked as a
family (status 1), and no enormous velocity from the touching new ends
(|v| below 3 m/s: the flow speed is below 1.5 m/s where the fiber is)."""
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
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
