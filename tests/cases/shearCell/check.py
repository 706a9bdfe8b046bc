#!/usr/bin/python3
"""Checks of the shear-cell case test (run.sh), from summary.json and the
CSVs of tutorials/shearCell/shearCellPost.py and the written clouds:

1. Periodic seeding: some fibers start across a cyclic pair (their
   unwrapped chain, rebuilt from segment 0 as the cloud does, reaches
   beyond the box in x or z), every segment centre lies in the box, and no
   two fibers overlap at the start, images included (the closest surface
   gap >= -1e-9 a: the packing keeps gaps >= 1e-3 a, positions carry 15
   digits).
2. No fiber crosses the walls: at every write, every hinge lies within
   |y| <= Ly/2 and no segment is parked (status 0).
3. Segment count and total length conserved: the count equal at every
   write, the total length to 1e-12 relative (the lengths are written
   with 15 digits: a sum of 376 of them is exact to ~1e-14), and every
   chain closed (consecutive hinges meet, modulo the periods) at the
   first and last writes.
4. psi(phi) at 16 % wider than the exact Jeffery orbits of the same
   initial orientations: interquartile widths over the window (strain
   3..5), difference > 3 times its bootstrap standard error (fibers
   resampled with their time series, shearCellPost.py): the chance that
   sampling alone gives z > 3 is 1.3e-3 (one-sided normal). Jeffery is
   the exact solution for the model's re (beadChain: rigid chains of 16
   beads have exactly its period), so the difference is the fibers'
   interactions (and the walls)."""
import json
import os
import sys

import numpy as np

run = sys.argv[1]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "../../../tutorials/shearCell"))
from shearCellPost import readDict, readField, writtenTimes  # noqa: E402

case = f"{run}/cell"
r = json.load(open(f"{run}/summary.json"))[0]
lo, hi, d, L, _ = readDict(case)
a = d/2
failures = []

# 1. Periodic seeding
t0 = writtenTimes(case)[0][1]
cl = f"{case}/{t0}/lagrangian/fiberCloud"
fid = readField(f"{cl}/fiberId").astype(int)
seg = readField(f"{cl}/segmentIndex").astype(int)
x0 = readField(f"{cl}/startHinge").reshape(-1, 3)
p = readField(f"{cl}/direction").reshape(-1, 3)
l = readField(f"{cl}/length")
c = x0 + 0.5*p*l[:, None]
if (c < lo - 1e-12).any() or (c > hi + 1e-12).any():
    failures.append("a segment centre outside the box at the start")
across = 0
for f in np.unique(fid):
    k = np.where(fid == f)[0]
    k = k[np.argsort(seg[k])]
    h = x0[k[0]] + np.concatenate([[np.zeros(3)], np.cumsum(p[k]*l[k][:, None], axis=0)])
    if (h[:, [0, 2]] < lo[[0, 2]]).any() or (h[:, [0, 2]] > hi[[0, 2]]).any():
        across += 1
K = np.loadtxt(f"{case}/checks.csv", delimiter=",", skiprows=1, ndmin=2)
print(f"seeding: {len(np.unique(fid))} fibers, {across} across a cyclic pair;"
      f" closest surface gap at the start {K[0, 5]:.4g} a")
if across == 0:
    failures.append("no fiber starts across a cyclic pair")
if not K[0, 5] >= -1e-9:
    failures.append(f"overlap at the start: gap {K[0, 5]} a")

# 2. Walls
print(f"walls: hinges beyond {r['hingesBeyondWalls']}, parked segments "
      f"{r['segmentsNotActive']}, closest wall gap {r['minWallGapOverA']:.3g} a")
if r["hingesBeyondWalls"] or r["segmentsNotActive"]:
    failures.append("a fiber crossed a wall")

# 3. Conservation
n0, nMin, nMax = r["segments"]
rel = r["lengthChange"]/r["length0"]
print(f"conservation: segments {n0} ({nMin}..{nMax}), total length change "
      f"{rel:.3g} relative over {len(K)} writes")
# The chains stay closed across the cyclic pairs: each segment's start
# hinge is its predecessor's end, up to a period in x and z (the particles
# sit in any image), at the first and the last write (1e-9 m: positions
# carry 15 digits of ~1e-2 m, the rebuilt hinges sum 4 segments)
span = hi - lo
worstGap = 0.0
for _, name in (writtenTimes(case)[0], writtenTimes(case)[-1]):
    cw = f"{case}/{name}/lagrangian/fiberCloud"
    fw = readField(f"{cw}/fiberId").astype(int)
    sw = readField(f"{cw}/segmentIndex").astype(int)
    xw = readField(f"{cw}/startHinge").reshape(-1, 3)
    pw = readField(f"{cw}/direction").reshape(-1, 3)
    lw = readField(f"{cw}/length")
    for f in np.unique(fw):
        k = np.where(fw == f)[0]
        k = k[np.argsort(sw[k])]
        gap = xw[k[1:]] - (xw[k[:-1]] + pw[k[:-1]]*lw[k[:-1]][:, None])
        for ax in (0, 2):
            gap[:, ax] -= span[ax]*np.round(gap[:, ax]/span[ax])
        if len(gap):
            worstGap = max(worstGap, float(np.abs(gap).max()))
print(f"chains: largest hinge mismatch {worstGap:.3g} m (modulo the periods)")
if not worstGap <= 1e-9:
    failures.append(f"a chain is open by {worstGap} m")
if not (n0 == nMin == nMax):
    failures.append("segment count changed")
if not rel <= 1e-12:
    failures.append(f"total length changed by {rel} relative")

# 4. psi wider than Jeffery
print(f"psi: IQR fibers {r['iqrFibersDeg']:.3f} deg, Jeffery "
      f"{r['iqrJefferyDeg']:.3f} deg, error {r['sampleErrorDeg']:.3f} deg, "
      f"z {r['z']:.2f} (window strain {r['window']}, {r['fibers']} fibers)")
if not r["z"] > 3:
    failures.append(f"psi not wider than Jeffery beyond 3 sampling errors (z {r['z']})")

if failures:
    print("FAILED: " + "; ".join(failures))
    sys.exit(1)
print("check.py: passed")
