#!/usr/bin/python3
"""rotationalCyclic: rigid fibers co-rotating with the frozen solid-body
rotation U = Omega x r through the rotational cyclic pair of a 90 degree
sector (run.sh). Usage: check.py <runDir> <fiberCases dir> [case [structural]]

Expected (exact for a rigid fiber in a rigid rotation, which is its own
force- and torque-free motion): every segment centre keeps its radius and z,
every direction keeps its angle to the local radial direction (the whole
configuration turns by Omega t about z), the centre angle advances at Omega
(modulo the 90 degree sector, in the frame of segment 0's particle), the
chains stay continuous across the pair (hinges of adjacent segments meet
after the sector rotation that relates their particles' frames), no segment
is lost or parked (status 0), the total length is kept.

Tolerances (derived). The flow is exact at every sample point: U is linear,
written exactly at cell and wall face centres, the leastSquares gradient is
exact for a linear field (across the rotational cyclic too: neighbour values
and deltas transformed), cellCentreGradient samples u_c + L_c (x - x_c). The
segment rotation rate is then Omega exactly and the directions turn by the
exact Rodrigues rotation each step. The only error is the time integration of
the first hinge x0 (a point on a circle, |x0| <= r0 = 1.7 mm) with dt Omega =
eps = 0.01 over n = 500 steps: one Euler start step (radial error eps^2/2,
phase error eps^3/3) then AB2 (local error 5/12 h^3 y''': phase error
5 eps^3/12 per step; amplitude growth eps^4/4 per step). So
  |dx0| <= r0 (eps^2/2 + eps^3/3 + 5 n eps^3/12 + n eps^4/4) = r0 * 2.6e-4
(a point integrated the same way in Python: phase 2.08e-4, radius 5.1e-5),
and each centre moves by the same vector (directions exact): that bounds the
radius and the position; an angle error <= |dx0| / r_min (r_min = 1.2 mm,
the smallest segment-centre radius). Factor 2 for the next-order terms (a
relative O(eps) = 1 %) and the sum of two error kinds. z and the chain
continuity are exact up to round-off: bound 1e-9 of the sector radius.
"""
import math
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import readCloud, times

run = sys.argv[1]
case = f"{run}/{sys.argv[3] if len(sys.argv) > 3 else 'fibers'}"
# "structural": cellPoint interpolation (point values by inverse-distance
# averaging, not exact for the linear field): no error bound is derived, the
# accuracy is printed only (z too: the point-interpolated gradient has
# du_x/dz != 0 near the walls, so Omega tilts); chain continuity, status,
# segment count, length and the crossings are asserted as for the exact run
structural = len(sys.argv) > 4 and sys.argv[4] == "structural"
OMEGA = 100.0
SECTOR = 0.5*math.pi
eps, n = OMEGA*1e-4, 500
r0, rMin = 1.7e-3, 1.2e-3
tolPos = 2*r0*(eps**2/2 + eps**3/3 + 5*n*eps**3/12 + n*eps**4/4)
tolAng = tolPos/rMin
tolExact = 1e-9*2e-3
failures = []


def wrap(a, period):
    """a into [-period/2, period/2)"""
    return (a + 0.5*period) % period - 0.5*period


def radialAngle(p, c):
    """Signed in-plane angle of p to the radial direction at c, and p_z"""
    er = np.array([c[0], c[1]])/math.hypot(c[0], c[1])
    et = np.array([-er[1], er[0]])
    return math.atan2(p[0]*et[0] + p[1]*et[1], p[0]*er[0] + p[1]*er[1]), p[2]


def rotZ(k):
    a = k*SECTOR
    return np.array([[math.cos(a), -math.sin(a), 0],
                     [math.sin(a), math.cos(a), 0], [0, 0, 1]])


ts = times(case)
clouds = {t: readCloud(case, t) for t in ts}
c0 = clouds[ts[0]]
nSeg0 = len(c0["length"])
len0 = float(np.sum(c0["length"]))


def segments(cl):
    """{(fiberId, index): (centre, direction, length)}"""
    out = {}
    for j in range(len(cl["length"])):
        p = cl["direction"][j]
        c = cl["startHinge"][j] + 0.5*cl["length"][j]*p
        out[(int(cl["fiberId"][j]), int(cl["segmentIndex"][j]))] = (c, p, cl["length"][j])
    return out


ref = segments(c0)
worst = {"r": 0, "z": 0, "pz": 0, "ang": 0, "gap": 0}
crossed = set()
prevTheta = {k: math.atan2(c[1], c[0]) for k, (c, p, l) in ref.items()}
for t in ts[1:]:
    cl = clouds[t]
    if len(cl["length"]) != nSeg0:
        failures.append(f"t {t}: {len(cl['length'])} segments, expected {nSeg0}")
        continue
    if np.any(cl["status"] != 0):
        failures.append(f"t {t}: status {cl['status']} (a segment parked)")
    if abs(float(np.sum(cl["length"])) - len0) > 1e-12*len0:
        failures.append(f"t {t}: total length {np.sum(cl['length'])} != {len0}")
    segs = segments(cl)
    for key, (c, p, l) in segs.items():
        cr, pr, _ = ref[key]
        r = math.hypot(c[0], c[1])
        th = math.atan2(c[1], c[0])
        if th < -1e-9 or th > SECTOR + 1e-9 or r < 1e-3 or r > 2e-3:
            failures.append(f"t {t} segment {key}: centre {c} outside the sector")
        # (written every 0.5 rad: a crossing shows as the angle going back)
        if th < prevTheta[key]:
            crossed.add(key)
        prevTheta[key] = th
        worst["r"] = max(worst["r"], abs(r - math.hypot(cr[0], cr[1])))
        worst["z"] = max(worst["z"], abs(c[2] - cr[2]))
        a, pz = radialAngle(p, c)
        a0, pz0 = radialAngle(pr, cr)
        worst["ang"] = max(worst["ang"], abs(wrap(a - a0, 2*math.pi)))
        worst["pz"] = max(worst["pz"], abs(pz - pz0))
    # Chains continuous across the pair: the end hinge of segment i-1 meets
    # the start hinge of segment i mapped by the sector rotation (k = -1, 0, 1)
    # that relates the frames of their particles
    for (f, i), (c, p, l) in segs.items():
        if i == 0:
            continue
        cp, pp, lp = segs[(f, i - 1)]
        end = cp + 0.5*lp*pp
        start = c - 0.5*l*p
        gap = min(np.linalg.norm(rotZ(k) @ start - end) for k in (-1, 0, 1))
        worst["gap"] = max(worst["gap"], gap)

for what, tol in (("r", tolPos), ("z", tolExact), ("pz", 1e-9), ("ang", tolAng),
                  ("gap", tolExact)):
    print(f"max |d{what}| {worst[what]:.3e} (tolerance {tol:.3e})")
    if worst[what] > tol and not (structural and what != "gap"):
        failures.append(f"segment {what} changed by {worst[what]:.3e} > {tol:.3e}")
if len(crossed) < nSeg0:
    failures.append(f"segments seen across the pair: {sorted(crossed)}"
                    f" (all {nSeg0} must cross it)")

# The orientation records (every 10 steps): centre of the unwrapped chain in
# the frame of segment 0's particle, p0, e
rows = np.loadtxt(f"{case}/postProcessing/fiberCloud/0/orientations.dat")
worstPhase, worstRad, worstE = 0, 0, 0
nCross = {}
for fid in (0, 1):
    R = rows[rows[:, 1] == fid]
    t, c, p0 = R[:, 0], R[:, 10:13], R[:, 6:9]
    e = R[:, 3:6]
    th = np.arctan2(c[:, 1], c[:, 0])
    rad = np.hypot(c[:, 0], c[:, 1])
    worstPhase = max(worstPhase, np.max(np.abs(wrap(th - th[0] - OMEGA*(t - t[0]), SECTOR))))
    worstRad = max(worstRad, np.max(np.abs(rad - rad[0])))
    for vec in (p0, e):
        a = np.array([radialAngle(vec[j], c[j])[0] for j in range(len(t))])
        worstE = max(worstE, np.max(np.abs(wrap(a - a[0], 2*math.pi))))
    # A crossing: the centre angle in segment 0's frame jumps back by the sector
    nCross[fid] = int(np.sum(np.diff(th) < -0.5*SECTOR))
print(f"orientations: max |d theta - Omega t| {worstPhase:.3e} (tolerance {tolAng:.3e}),"
      f" max |d r| {worstRad:.3e} (tolerance {tolPos:.3e}), max angle to radial"
      f" {worstE:.3e} (tolerance {tolAng:.3e}), crossings {nCross}")
if worstPhase > tolAng and not structural:
    failures.append(f"centre angle off Omega t by {worstPhase:.3e}")
if worstRad > tolPos and not structural:
    failures.append(f"centre radius changed by {worstRad:.3e}")
if worstE > tolAng and not structural:
    failures.append(f"p0 or e angle to the radial direction changed by {worstE:.3e}")
if min(nCross.values()) < 3:
    failures.append(f"crossings of the pair {nCross}, expected 3 per fiber")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("rotationalCyclic check: passed")
