#!/usr/bin/python3
"""2-D: both fibers are still there with all segments (status 0), their
hinges stay in the plane z = 0 (|z| <= 1e-12: round-off of the chain
rebuild), the directions have no z part (|p_z| <= 1e-12), and they moved in
the plane (the shear carried them). foamToVTK wrote the status and
hingeAngle arrays."""
import glob
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import readCloud, times

case = sys.argv[1]
failures = []
ts = times(case)[1:]
first = None
for t in ts:
    c = readCloud(case, t)
    if len(c["length"]) != 6 or len(set(c["fiberId"].astype(int))) != 2:
        failures.append(f"time {t}: {len(c['length'])} segments")
    if (c["status"] != 0).any():
        failures.append(f"time {t}: status {c['status']}")
    z = np.abs(c["startHinge"][:, 2]).max()
    pz = np.abs(c["direction"][:, 2]).max()
    if z > 1e-12 or pz > 1e-12:
        failures.append(f"time {t}: out of plane |z| {z:.3g}, |p_z| {pz:.3g}")
    first = c if first is None else first
last = readCloud(case, ts[-1])
moved = np.abs(last["startHinge"][:, :2] - first["startHinge"][:, :2]).max()
print(f"twoD: {len(ts)} times, max |z| {np.abs(last['startHinge'][:, 2]).max():.3g}, "
      f"in-plane motion {moved:.3f} m, max hinge angle {last['hingeAngle'].max():.4f} rad")
if moved < 0.1:
    failures.append("the fibers did not move")
vtps = sorted(glob.glob(f"{case}/VTK/lagrangian/fiberCloud/*.vtp"))
if not vtps:
    failures.append("no .vtp from foamToVTK")
else:
    text = open(vtps[-1], errors="replace").read()
    for name in ("status", "hingeAngle", "fiberId"):
        if f"Name='{name}'" not in text:
            failures.append(f"{vtps[-1]}: no {name} array")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
