#!/usr/bin/python3
"""Checks of the gate tutorial at a small size (issue 10). Arguments: the
tutorial's run directory, the fiber case in it (fibers-<fiber>-<matrix>).

- the flow: simpleFoam, laminar, transportModel BirdCarreau, converged
  (residualControl's "SIMPLE solution converged") on the gate mesh
  (blockMesh's 6400 cells, one thick: frontAndBack empty), and fiberFoam
  in the planar mode;
- fibers pass the gate: rows in crossings_afterGate.csv (direction +1);
- at every written time: no segment parked beyond a wall (status <= 1),
  every direction exactly in the plane (p_z = 0: the planar mode keeps it
  bit for bit), the segments in the cloud plus those removed at the outlet
  (crossings_outlet.csv's nSegments, rows up to that time) equal the seeded
  ones, and so does the length (cloud + outlet contourLength) to the
  round-off of the sums (n eps L);
- every cut in breakage.csv has theta > thetaCrit, and thetaCrit equals
  2 sigmaU l_h/(E d) (src/fiberCore/breakage/HingeBreakage.H: l_h the mean
  of the two segments at the hinge) to 1e-12, with sigmaU and E from the
  case's fiberCloudProperties, d and the segment lengths from the seeded
  cloud, each parent's segments followed through its cuts (and checked
  against the last written cloud)."""
import csv
import glob
import os
import re
import sys

import numpy as np

run, pair = sys.argv[1], sys.argv[2]
case = f"{run}/{pair}"
flow = f"{run}/flow-{pair.split('-', 2)[2]}"
sys.path.insert(0, f"{os.path.dirname(os.path.abspath(__file__))}/../fiberCases")
from fiberCases import readCloud, times  # noqa: E402

failures = []
eps = np.finfo(float).eps

# the flow
transport = open(f"{flow}/constant/transportProperties").read()
if not re.search(r"^\s*transportModel\s+BirdCarreau\s*;", transport, re.M):
    failures.append("the flow's transportModel is not BirdCarreau")
if "laminar" not in open(f"{flow}/constant/turbulenceProperties").read():
    failures.append("the flow is not laminar")
if "SIMPLE solution converged" not in open(f"{flow}/log.simpleFoam").read():
    failures.append("simpleFoam did not converge (residualControl)")
mesh = open(f"{flow}/log.blockMesh").read()
m = re.search(r"nCells:\s*(\d+)", mesh)
if not m or int(m.group(1)) != 6400:
    failures.append(f"not the gate mesh: {m.group(0) if m else 'no nCells'}")
log = open(f"{case}/log.fiberFoam").read()
if "planar mode" not in log:
    failures.append("fiberFoam did not run in the planar mode")


def rows(name):
    out = []
    for path in glob.glob(f"{case}/postProcessing/fiberCloud/*/{name}.csv"):
        with open(path) as f:
            out += list(csv.DictReader(f))
    return out


after = [r for r in rows("crossings_afterGate") if int(r["direction"]) > 0]
before = [r for r in rows("crossings_beforeGate") if int(r["direction"]) > 0]
outlet = [(float(r["time"]), int(r["nSegments"]), float(r["contourLength"]))
          for r in rows("crossings_outlet")]
cuts = rows("breakage")
if not after:
    failures.append("no fiber crossed afterGate")

# the written clouds
ts = times(case)
first = readCloud(case, ts[0])
nSeg0, L0 = len(first["length"]), first["length"].sum()
worstPz, worstDL = 0.0, 0.0
for t in ts:
    c = readCloud(case, t)
    tf = float(t) * (1 + 1e-12)
    gone = [(n, ln) for tc, n, ln in outlet if tc <= tf]
    nSeg = len(c["length"]) + sum(n for n, _ in gone)
    dL = abs(c["length"].sum() + sum(ln for _, ln in gone) - L0) / L0
    pz = np.abs(c["direction"][:, 2]).max() if len(c["length"]) else 0.0
    worstPz, worstDL = max(worstPz, pz), max(worstDL, dL)
    if (c["status"] > 1).any():
        failures.append(f"time {t}: {(c['status'] > 1).sum()} segments parked beyond a wall")
    if pz != 0:
        failures.append(f"time {t}: |p_z| {pz:.3g}, not 0")
    if nSeg != nSeg0:
        failures.append(f"time {t}: {nSeg} segments (cloud + outlet), {nSeg0} seeded")
    if dL > 2 * (nSeg0 + 1) * eps:
        failures.append(f"time {t}: total length (cloud + outlet) changed by {dL:.3g} of the seeded")

# the cuts: theta_crit recomputed, each parent's segments followed
props = open(f"{case}/constant/fiberCloudProperties").read()
E = float(re.search(r"\bE\s+([^;\s]+)\s*;", props).group(1))
sigmaU = float(re.search(r"\bsigmaU\s+([^;\s]+)\s*;", props).group(1))
ids, idx = first["fiberId"].astype(int), first["segmentIndex"].astype(int)
segs, diam = {}, {}
for f in set(ids):
    k = np.where(ids == f)[0]
    k = k[np.argsort(idx[k])]
    segs[f], diam[f] = list(first["length"][k]), first["diameter"][k[0]]
byStep = {}
for r in cuts:
    byStep.setdefault((float(r["time"]), int(r["parentId"])), []).append(r)
worstRel = 0.0
for (t, parent), rs in sorted(byStep.items()):
    rs.sort(key=lambda r: int(r["hinge"]))
    if parent not in segs:
        failures.append(f"cut at time {t}: parent {parent} unknown")
        continue
    ls, d = segs.pop(parent), diam[parent]
    hinges = [int(r["hinge"]) for r in rs]
    for r, h in zip(rs, hinges):
        th, thc = float(r["theta"]), float(r["thetaCrit"])
        expect = 2 * sigmaU * 0.5 * (ls[h - 1] + ls[h]) / (E * d)
        worstRel = max(worstRel, abs(thc - expect) / expect)
        if not th > thc:
            failures.append(f"cut at time {t}: theta {th} not beyond thetaCrit {thc}")
        if abs(thc - expect) > 1e-12 * expect:
            failures.append(f"cut at time {t}: thetaCrit {thc}, 2 sigmaU l_h/(E d) = {expect}")
    cutsAt = [0] + hinges + [len(ls)]
    children = [int(r["childId0"]) for r in rs] + [int(rs[-1]["childId1"])]
    for child, a, b in zip(children, cutsAt[:-1], cutsAt[1:]):
        segs[child], diam[child] = ls[a:b], d
last = readCloud(case, ts[-1])
for f in set(last["fiberId"].astype(int)):
    k = last["fiberId"].astype(int) == f
    if f not in segs or abs(last["length"][k].sum() - sum(segs[f])) > 1e-12 * sum(segs[f]):
        failures.append(f"fiber {f} of the last write is not a followed piece")

print(f"gateContraction: {len(ts)} writes, {len(set(ids))} fibers ({nSeg0} segments) "
      f"seeded, {len(before)} crossed beforeGate, {len(after)} afterGate, "
      f"{len(outlet)} left at the outlet, {len(cuts)} cuts (thetaCrit to {worstRel:.2g}); "
      f"max |p_z| {worstPz:.3g}, length drift {worstDL:.3g}")
for f in failures[:20]:
    print("FAILED:", f)
if len(failures) > 20:
    print(f"FAILED: ... {len(failures) - 20} more")
sys.exit(1 if failures else 0)
