#!/usr/bin/python3
"""wallPatches checks.

step case, at every write time:
- no segment lost or parked beyond a wall: 12 segments, status 0;
- every axis end inside the (facetted) domain;
- the closest axis-wall distance, computed here by brute force against
  every triangle of the mesh's wall faces (read from constant/polyMesh),
  stays >= a - delta. Load bound: the flow drives all four fibers into the
  same corner, where they rest on each other, so one wall contact can
  hold at most the drag of all of them at the full flow speed,
  F <= 4 x 6 pi eta a (L/d) |u| = 4 x 6 pi 1 0.05 9 0.25 = 8.48 N =
  94 Aev (Aev = eta gdotRef l^2 = 0.09 N, l = 0.3). (One fiber's drag,
  23.6 Aev, bound 0.684 a, is exceeded in the pile: 0.665 a was seen.)
  The concave corners here open 90 or 118 degrees (normals
  at 90 or 62 degrees, n1.n2 >= 0), where neither wall carries more than
  the load (N1 n1 + N2 n2 = F). Steady overlap delta = (a/Bev)
  ln(F/Aev + exp(-Bev hc)) = 0.454 a, so the bound is 0.546 a = 0.0273 m.
  Explicit contact steps are stable while dt k m < 2, with the stiffness
  k = Bev F/a = 424 N/m for one fiber's load and the mobility of a segment end m = 4/zeta
  (translation 1/zeta plus rotation (l/2)^2 12/(zeta l^2)), zeta = 6 pi
  eta a l/d = 2.83 N s/m: dt = 0.0025 gives 1.5 (0.005 gave 3.0 and
  blew up in the corner).
The run must have used the walls: at the end at least two fibers lie on
the curved floor (all segment centres at y < -0.6, past the step edge) and
the closest approach came within the cut-off (1 + hc) a.

flat cases: wallPatches and wallPlanes give the same trajectories. The
face planes of the two models differ only in the point taken on them, so
the wall heights differ by rounding, ~1e-16 x 1 m; forces by Bev 1e-16/a
= 2e-14 relative; one step moves a segment by dt |u| = 1e-3 m, so the
difference grows by <= 2e-14 x 1e-3 m per step (the contact relaxes normal
errors, dt k/zeta < 1; tangential ones are neutral) : <= 800 x 2e-17 m =
2e-14 m after 800 steps, 1e-17 m in the direction. Tolerance 1e-9 m
(1e-8 a) on startHinge and 1e-9 on direction: five orders above that,
and six below a visible difference."""
import math
import re
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import readCloud, readField, times

run = sys.argv[1]
failures = []


def wallTriangles(case):
    """Triangles (n, 3, 3) of the faces of every wall patch"""
    pts = readField(f"{case}/constant/polyMesh/points")
    with open(f"{case}/constant/polyMesh/faces") as f:
        text = f.read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    faces = [list(map(int, m.group(1).split()))
             for m in re.finditer(r"\d+\(([\d ]+)\)", body)]
    with open(f"{case}/constant/polyMesh/boundary") as f:
        btext = f.read()
    tris = []
    for m in re.finditer(r"(\w+)\s*\{([^}]*)\}", btext):
        entries = dict(re.findall(r"(\w+)\s+([^;]+);", m.group(2)))
        if entries.get("type") != "wall":
            continue
        s, n = int(entries["startFace"]), int(entries["nFaces"])
        for fc in faces[s:s + n]:
            for k in range(1, len(fc) - 1):
                tris.append([pts[fc[0]], pts[fc[k]], pts[fc[k + 1]]])
    return np.array(tris), pts


def segmentWallDistance(x0, p, l, T):
    """Axis-wall distance: the distance to a triangle along the axis is
    convex in s, so a ternary search per triangle finds it ((2/3)^60 l)"""
    lo = np.zeros(len(T))
    hi = np.full(len(T), l)
    for _ in range(60):
        m1, m2 = lo + (hi - lo) / 3, hi - (hi - lo) / 3
        d1 = _along(x0, p, m1, T)
        d2 = _along(x0, p, m2, T)
        left = d1 < d2
        hi = np.where(left, m2, hi)
        lo = np.where(left, lo, m1)
    return _along(x0, p, 0.5 * (lo + hi), T).min()


def _along(x0, p, s, T):
    """Distance of x0 + s_i p to triangle i"""
    X = x0 + s[:, None] * p
    P0, P1, P2 = T[:, 0], T[:, 1], T[:, 2]
    n = np.cross(P1 - P0, P2 - P0)
    nh = n / np.linalg.norm(n, axis=1)[:, None]
    h = np.einsum("ij,ij->i", X - P0, nh)
    f = X - h[:, None] * nh
    inside = np.ones(len(T), bool)
    for A, B in ((P0, P1), (P1, P2), (P2, P0)):
        inside &= np.einsum("ij,ij->i", np.cross(B - A, f - A), n) >= 0
    best = np.full(len(T), np.inf)
    for A, B in ((P0, P1), (P1, P2), (P2, P0)):
        d = B - A
        t = np.clip(np.einsum("ij,ij->i", X - A, d) / np.einsum("ij,ij->i", d, d), 0, 1)
        best = np.minimum(best, np.linalg.norm(A + t[:, None] * d - X, axis=1))
    return np.where(inside, np.minimum(np.abs(h), best), best)


# ---- step case ---------------------------------------------------------------
case = f"{run}/step"
a, Bev, hc, d = 0.05, 10.0, math.log(1e3) / 10.0, 0.1
Aev = 1.0 * 1.0 * 0.3**2
F = 4 * 6 * math.pi * 1.0 * a * (0.9 / d) * math.hypot(0.2, 0.15)
delta = (a / Bev) * math.log(F / Aev + math.exp(-Bev * hc))
bound = a - delta
T, pts = wallTriangles(case)
arc = pts[(pts[:, 1] < -0.999) & (np.abs(pts[:, 2] + 0.4) < 1e-9)]
arc = arc[np.argsort(arc[:, 0])]


def inside(x):
    """In the facetted step channel (closed walls)"""
    if abs(x[2]) > 0.4 or x[0] < -2 or x[0] > 2 or x[1] > 1:
        return False
    if x[0] <= 0:
        return x[1] >= 0
    return x[1] >= np.interp(x[0], arc[:, 0], arc[:, 1])


dmin, tmin = np.inf, None
for t in times(case)[1:]:
    c = readCloud(case, t)
    if len(c["length"]) != 12 or (c["status"] != 0).any():
        failures.append(f"step, time {t}: {len(c['length'])} segments, status {c['status']}")
    x, p, l = c["startHinge"], c["direction"], c["length"]
    for k in range(len(l)):
        for e in (x[k], x[k] + l[k] * p[k]):
            if not inside(e):
                failures.append(f"step, time {t}: segment {k} end {e} beyond a wall")
        near = T[np.abs(T[:, :, 0].mean(axis=1) - x[k][0] - 0.5 * l[k] * p[k][0]) < 1.0]
        dk = segmentWallDistance(x[k], p[k], l[k], near)
        if dk < dmin:
            dmin, tmin = dk, t
last = readCloud(case, times(case)[-1])
centres = last["startHinge"] + 0.5 * last["length"][:, None] * last["direction"]
onArc = [f for f in set(last["fiberId"].astype(int))
         if (centres[last["fiberId"] == f][:, 1] < -0.6).all()]
print(f"wallPatches step: {len(T)} wall triangles; closest axis-wall distance "
      f"{dmin:.5f} m = {dmin / a:.4f} a at t = {tmin}; bound a - delta = {bound:.5f} m "
      f"(delta = {delta / a:.3f} a, F <= {F / Aev:.1f} Aev); fibers on the curved floor "
      f"at the end: {sorted(onArc)}")
if dmin < bound:
    failures.append(f"step: axis-wall distance {dmin} < {bound}")
if dmin > (1 + hc) * a:
    failures.append(f"step: no wall contact (closest {dmin} beyond the cut-off)")
if len(onArc) < 2:
    failures.append(f"step: only fibers {onArc} reached the curved floor past the step")

# ---- flat cases: wallPatches == wallPlanes -----------------------------------
ref, new = f"{run}/flatPlanes", f"{run}/flatPatches"
tr, tn = times(ref), times(new)
if tr != tn or len(tr) < 10:
    failures.append(f"flat: write times differ or too few: {tr} / {tn}")
dx = dp = 0.0
lowest, slid = np.inf, 0.0
x00 = readCloud(ref, tr[0])["startHinge"]
for t in tr[1:]:
    r, n = readCloud(ref, t), readCloud(new, t)
    if len(r["length"]) != 6 or len(n["length"]) != 6 or (n["status"] != 0).any():
        failures.append(f"flat, time {t}: segments {len(n['length'])}, status {n['status']}")
        continue
    dx = max(dx, np.abs(r["startHinge"] - n["startHinge"]).max())
    dp = max(dp, np.abs(r["direction"] - n["direction"]).max())
    ends = r["startHinge"] + r["length"][:, None] * r["direction"]
    lowest = min(lowest, np.minimum(r["startHinge"][:, 1], ends[:, 1]).min())
    slid = max(slid, (r["startHinge"][:, 0] - x00[:, 0]).min())
print(f"wallPatches flat: max |startHinge difference| {dx:.3e} m, max |direction "
      f"difference| {dp:.3e} (tolerance 1e-9); lowest axis point {lowest:.5f} "
      f"(wall -0.5 + a = -0.45); every segment slid >= {slid:.3f} m")
if dx > 1e-9 or dp > 1e-9:
    failures.append(f"flat: wallPatches differs from wallPlanes by {dx} m, {dp}")
if lowest > -0.5 + 2 * a or slid < 0.1:
    failures.append(f"flat: fibers did not slide on the wall (lowest {lowest}, slid {slid})")
for f in failures[:20]:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
