#!/usr/bin/python3
"""Checks the fiberFitCI case test (run.sh): the closure-free fit on a
dilute cloud of rigid fibers in simple shear returns C_I at the noise floor.

The noise floor, derived. With the closure-free option the model at
C_I = 0 is the RK4 Jeffery rotation of the very orientations measured at
t0, with the beadChain rule re = sqrt((N_b^2 + 1)/2), whose Jeffery period
is the bead chain's exactly (docs/model.md "Jeffery orbits"). There is no
sampling error: what is left is how the fibers' own rotation departs from
it,
- AB2 at gdot dt = 0.01: phase error (5/12)(gdot dt)^2 = 4.2e-5 of the
  angle turned (< pi in 20 s, 0.44 of the period): 1.3e-4 rad; its start
  (one Euler step) (gdot dt)^2/2 = 5e-5 rad;
- the stiff hinges (E/(eta gdot) = 1e9): bends < 1e-5 rad;
so |d theta| <= 2e-4 rad, and as |d(p_i p_j)/d theta| <= 1 each component
of A departs by eps <= 2e-4 (written with 15 digits). Over the n samples
and the 4 in-plane components, sqrt(S(0)) = ||A_fib - A_model(0)|| <=
eps sqrt(4 n): asserted (the fibers rotate as the model's Jeffery).
The utility's ciFloor is the smallest C_I at which the model departs from
its C_I = 0 solution by 2 sqrt(S(0)); any C_I the fit prefers to 0 lies
below it (triangle inequality, docs/model.md). Asserted: C_I <= ciFloor
(+ the golden-section tolerance 1e-4 relative), and ciFloor far below the
dissertation's lowest C_I (0.003, Table 7): < 0.003/10. This is the noise
floor, stated: C_I = 0 to within ciFloor.
Also: all 19 fibers near the pathline at the 21 written times; the
pathline at its seed (u = 0 on y = 0); A_zz = 0 (planar); the PNG; a
cellZone volume (topoSet) over the same fibers gives the same fit. The
same floor checks in 3-D (threeD/: 9 components, sqrt(S(0)) <= eps
sqrt(9 n)).
The hybrid closure's C_I on the same data is printed (the closure's own
error, with no interaction to fit)."""
import csv
import math
import os
import sys

run = sys.argv[1]
failures = []


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


freeRows = rows(f"{run}/fitClosureFree/summary.csv")
free = freeRows[0]
hyb = rows(f"{run}/fitHybrid/summary.csv")[0]
path = rows(f"{run}/fitClosureFree/cloud.csv")

n = int(free["nSamples"]) - 1
CI, floor, S0 = float(free["CI"]), float(free["ciFloor"]), float(free["S0"])
eps = 2e-4
apriori = eps*math.sqrt(4*n)
print(f"closureFree: C_I = {CI:.3e}, ciFloor = {floor:.3e}; sqrt(S0) = {math.sqrt(S0):.3e} "
      f"(a priori bound {apriori:.3e}), ||s(0)|| = {float(free['s0']):.1f}; "
      f"lambda {float(free['lambda']):.6f}, re {float(free['aspectRatio']):.4f}")
print(f"hybrid closure on the same data: C_I = {float(hyb['CI']):.3e}, ciFloor = "
      f"{float(hyb['ciFloor']):.3e}, S = {float(hyb['residual']):.3e}")

if free["status"] != "fitted" or free["planar"] != "true":
    failures.append(f"closureFree: status {free['status']}, planar {free['planar']}")
if n + 1 != 21 or int(free["minFibers"]) != 19 or int(free["maxFibers"]) != 19:
    failures.append(f"{n + 1} samples, {free['minFibers']}..{free['maxFibers']} fibers: expected 21, 19")
# int gdot dt along the pathline: gdot = 1 for 20 s (trapezoid: exact)
if abs(float(free["strain"]) - 20) > 1e-9:
    failures.append(f"strain {free['strain']}, expected gdot t = 20")
if abs(float(free["aspectRatio"]) - math.sqrt(101/2)) > 1e-12:
    failures.append(f"effective aspect ratio {free['aspectRatio']}, beadChain rule sqrt(101/2)")
if not math.sqrt(S0) <= apriori:
    failures.append(f"sqrt(S0) {math.sqrt(S0):.3e} above the a priori departure {apriori:.3e}")
if not CI <= floor*(1 + 1e-4) + 1e-9:
    failures.append(f"C_I {CI:.3e} above the noise floor {floor:.3e}")
if not floor < 3e-4:
    failures.append(f"noise floor {floor:.3e} not below 0.003/10")
x0 = [float(path[0][c]) for c in "xyz"]
for r in path:
    if max(abs(float(r[c]) - a) for c, a in zip("xyz", x0)) > 1e-12:
        failures.append(f"pathline moved to {[r[c] for c in 'xyz']} at t = {r['t']}")
        break
    if float(r["fiberAzz"]) != 0 or float(r["ftAzz"]) != 0:
        failures.append(f"A_zz not 0 at t = {r['t']}")
        break
# the cellZone volume holds the same fibers: the same start, the same fit
zone = [r for r in freeRows if r["name"] == "zone"]
if len(zone) != 1 or any(zone[0][k] != free[k] for k in ("CI", "residual", "S0", "ciFloor", "t0", "nSamples")):
    failures.append(f"the cellZone volume's fit differs from the box's: {zone}")
if not os.path.getsize(f"{run}/fitClosureFree/cloud.png") > 1000:
    failures.append("no cloud.png")
# 3-D: the same floor argument with the 9 components of A
d3 = rows(f"{run}/threeD/postProcessing/fiberFitCI/summary.csv")[0]
n3 = int(d3["nSamples"]) - 1
CI3, floor3, S03 = float(d3["CI"]), float(d3["ciFloor"]), float(d3["S0"])
print(f"3-D closureFree: C_I = {CI3:.3e}, ciFloor = {floor3:.3e}; sqrt(S0) = {math.sqrt(S03):.3e} "
      f"(a priori bound {eps*math.sqrt(9*n3):.3e}), {d3['minFibers']} fibers, planar {d3['planar']}")
if d3["status"] != "fitted" or d3["planar"] != "false" or n3 + 1 != 21 or int(d3["minFibers"]) != 19:
    failures.append(f"3-D: status {d3['status']}, planar {d3['planar']}, {n3 + 1} samples, "
                    f"{d3['minFibers']} fibers")
if not math.sqrt(S03) <= eps*math.sqrt(9*n3):
    failures.append(f"3-D: sqrt(S0) {math.sqrt(S03):.3e} above the a priori departure")
if not CI3 <= floor3*(1 + 1e-4) + 1e-9 or not floor3 < 3e-4:
    failures.append(f"3-D: C_I {CI3:.3e}, noise floor {floor3:.3e}")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
