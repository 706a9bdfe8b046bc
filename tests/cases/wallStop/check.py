#!/usr/bin/python3
"""Wall: no segment is lost (6 segments, status 0 at every write time), both
fibers reached the wall (lowest axis point within 2a of it: without the wall
they would be 0.7 m beyond it by t = 12), and none is pushed into it deeper
than the excluded-volume law allows. Load bound: the whole fiber's drag in
the uniform flow, 6 pi eta a (L/d) U = 1.41 N = 5.65 Aev, taken by a single
segment (the tilted fiber rests on its cap): overlap delta =
(a/Bev) ln(F/Aev + exp(-Bev hc)) = 0.0087 m = 0.17 a, so every axis point
stays at y >= -0.5 + a - delta = -0.4587."""
import math
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import readCloud, times

case = sys.argv[1]
a, Bev, hc, Aev = 0.05, 10.0, math.log(1e3) / 10.0, 0.25
F = 6 * math.pi * 1.0 * a * 15 * 0.1
delta = (a / Bev) * math.log(F / Aev + math.exp(-Bev * hc))
bound = -0.5 + a - delta
failures = []
lowest = {}
for t in times(case)[1:]:
    c = readCloud(case, t)
    if len(c["length"]) != 6 or (c["status"] != 0).any():
        failures.append(f"time {t}: {len(c['length'])} segments, status {c['status']}")
    ends = c["startHinge"] + c["length"][:, None] * c["direction"]
    y = np.minimum(c["startHinge"][:, 1], ends[:, 1])
    for f in set(c["fiberId"].astype(int)):
        lowest[f] = y[c["fiberId"] == f].min()
    if y.min() < bound:
        failures.append(f"time {t}: axis at y = {y.min():.5f} < {bound:.5f}")
print(f"wallStop: lowest axis points at the end {lowest}, bound {bound:.5f} "
      f"(delta {delta / a:.3f} a)")
for f, y in lowest.items():
    if y > -0.5 + 2 * a:
        failures.append(f"fiber {f} did not reach the wall (lowest y {y})")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
