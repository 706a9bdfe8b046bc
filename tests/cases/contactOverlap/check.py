#!/usr/bin/python3
"""No overlap below 2a - delta at any write time, with the overlap bound of
the excluded-volume law derived from the largest load a segment can see.

Load bound: the hydrodynamic force pressing a segment into a neighbour is at
most the drag of a whole fiber (N_b = L/d beads, 6 pi eta a each) moving at
the largest relative flow speed in the channel, gdot H (H = 1 m):
    F <= 6 pi eta a (L/d) gdot H = 6 pi 1 0.05 15 1 = 14.1 N = 56.5 Aev,
(a fiber in contact with several others gets each push through its own
contacts; a conservative bound for one contact). The steady overlap under F
is delta = (a/Bev) ln(F/Aev + exp(-Bev hc)) = 0.0202 m = 0.40 a, so every
pair of segment axes (not hinge neighbours) must stay >= 2a - delta =
0.0798 m apart. Capsule distances are recomputed here with numpy from the
written startHinge, direction and length. The run must bring fibers within
the cut-off (2 + hc) a = 0.1345 m, or it tests nothing."""
import math
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import readCloud, segDist, times

case = sys.argv[1]
a, Bev, hc = 0.05, 10.0, math.log(1e3) / 10.0
Aev = 1.0 * 1.0 * 0.5**2
F = 6 * math.pi * 1.0 * a * (1.5 / 0.1) * 1.0 * 1.0
delta = (a / Bev) * math.log(F / Aev + math.exp(-Bev * hc))
bound = 2 * a - delta
failures = []
dmin, tmin = np.inf, None
for t in times(case)[1:]:
    c = readCloud(case, t)
    x, p, l = c["startHinge"], c["direction"], c["length"]
    fid, si = c["fiberId"].astype(int), c["segmentIndex"].astype(int)
    for i in range(len(l)):
        for j in range(i + 1, len(l)):
            if fid[i] == fid[j] and abs(si[i] - si[j]) <= 1:
                continue
            if np.linalg.norm(x[i] + 0.5 * l[i] * p[i] - x[j] - 0.5 * l[j] * p[j]) > 1.2:
                continue
            d = segDist(x[i], p[i], l[i], x[j], p[j], l[j])
            if d < dmin:
                dmin, tmin = d, t
    if (c["status"] >= 2).any():
        failures.append(f"time {t}: a segment left the domain (status >= 2)")
print(f"contactOverlap: closest axes {dmin:.5f} m = {dmin / a:.4f} a at t = {tmin}; "
      f"bound 2a - delta = {bound:.5f} m (delta = {delta / a:.3f} a, F <= {F / Aev:.1f} Aev)")
if dmin < bound:
    failures.append(f"overlap: {dmin} < {bound}")
if dmin > (2 + hc) * a:
    failures.append(f"no contact: closest axes {dmin} beyond the cut-off")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
