#!/usr/bin/python3
"""Checks parallelBreakage: the reconstructed 2-rank run against the serial
one, at every write time.
- Fiber ids unique over processors: every id's segment indices are 0..N-1
  (two pieces with one id would repeat indices), the ids are those of the
  serial run (the same number of new pieces from the same next id), and no
  piece kept a parent id.
- Total length exact (4.0: a split changes no segment length) and the same
  segments as serial: the sorted rows (startHinge, direction, length) equal
  to the bit (each fiber's step is the serial arithmetic, on one processor).
- The cut records: as many rows in breakage.csv as in serial, and the same
  cuts (time, hinge, theta, thetaCrit, x, y, z) as a set. The ids in the
  rows may be a permutation of serial's: serial numbers the pieces in the
  law's fiber order over all fibers, parallel in processor order
  (globalIndex offsets; docs/parallel.md)."""
import csv
import sys

import numpy as np

sys.path.insert(0, sys.argv[3])
from fiberCases import readCloud, times

serial, par = sys.argv[1], sys.argv[2]
failures = []
ts = times(serial)[1:]          # time 0 is fiberSeed's (binary)
if times(par)[1:] != ts:
    sys.exit(f"parallelBreakage: write times {times(par)} vs serial {times(serial)}")


def rows(c):
    return np.array(sorted(map(tuple, np.column_stack(
        [c["startHinge"], c["direction"], c["length"]]))))


for t in ts:
    cs, cp = readCloud(serial, t), readCloud(par, t)
    ids = cp["fiberId"].astype(int)
    for i in set(ids):
        idx = np.sort(cp["segmentIndex"][ids == i].astype(int))
        if not np.array_equal(idx, np.arange(len(idx))):
            failures.append(f"time {t}: fiber {i} segment indices {idx}")
    if sorted(set(ids)) != sorted(set(cs["fiberId"].astype(int))):
        failures.append(f"time {t}: ids {sorted(set(ids))} vs serial "
                        f"{sorted(set(cs['fiberId'].astype(int)))}")
    if cp["length"].sum() != 4.0 or cs["length"].sum() != 4.0:
        failures.append(f"time {t}: total length {cp['length'].sum()!r} (serial "
                        f"{cs['length'].sum()!r}) != 4.0")
    if not np.array_equal(rows(cs), rows(cp)):
        d = np.abs(rows(cs) - rows(cp)).max() if rows(cs).shape == rows(cp).shape else None
        failures.append(f"time {t}: segments differ from serial (largest {d})")
last = readCloud(par, ts[-1])
nF = len(set(last["fiberId"].astype(int)))
if nF < 4 or min(set(last["fiberId"].astype(int))) < 2:
    failures.append(f"{nF} fibers at the end, ids {sorted(set(last['fiberId']))}:"
                    " both fibers must have broken, no piece keeping id 0 or 1")


def cuts(case):
    with open(f"{case}/postProcessing/fiberCloud/0/breakage.csv") as fh:
        r = list(csv.DictReader(fh))
    keys = ("time", "hinge", "theta", "thetaCrit", "x", "y", "z")
    return len(r), sorted(tuple(row[k] for k in keys) for row in r)


ns, cs_ = cuts(serial)
np_, cp_ = cuts(par)
if ns != np_ or cs_ != cp_:
    failures.append(f"breakage.csv: {np_} cuts vs serial {ns}, or other cuts")
print(f"parallelBreakage: {len(ts)} write times, {nF} fibers at t = {ts[-1]}, "
      f"ids {sorted(set(last['fiberId'].astype(int)))}, {np_} cuts, total length "
      f"{last['length'].sum()!r}")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
