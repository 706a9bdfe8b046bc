#!/usr/bin/python3
# fiberFoam: fiber-segment simulation in OpenFOAM flows
# License: GPL-3.0-or-later
"""checkFreeSurface.py CASE XFREE DX: the free-surface rule of CASE
(freeSurface.sh): the cloud's check at every write time (lowest alpha at
the segment centres >= 0.5), every written centre at x <= XFREE + 1e-9 m,
the leading centre within 0.7 DX of XFREE at the end, the fibers whole."""
import os
import re
import sys

case, xfree, dx = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
log = open(os.path.join(case, "log.fiberFoam")).read()
checks = re.findall(r"time (\S+): free surface alpha.polymer = 0.5: (\d+) segment"
                    r" centres, lowest alpha.polymer (\S+); (\d+) fiber steps projected", log)
ok = True
if len(checks) < 20:
    print(f"{case}: {len(checks)} write-time checks, expected 20")
    ok = False
lowest = min(float(c[2]) for c in checks)
projected = sum(int(c[3]) for c in checks)
print(f"{case}: {len(checks)} write-time checks, lowest alpha at a centre {lowest:.6g},"
      f" {projected} projected fiber steps")
ok &= lowest >= 0.5 and projected > 0


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fiberCases"))
from fiberCases import readCloud, times  # noqa: E402

xmax_all, xmax_end, n_end = -1.0, -1.0, 0
ts = [t for t in times(case) if float(t) > 0]
for t in ts:
    c = readCloud(case, t)
    x = c["startHinge"] + 0.5*c["length"][:, None]*c["direction"]
    xmax_all = max(xmax_all, x[:, 0].max())
    if t == ts[-1]:
        xmax_end, n_end = x[:, 0].max(), len(x)
print(f"{case}: largest written centre x {xmax_all:.12g} m (surface {xfree} m),"
      f" leading centre at the end {xmax_end:.12g} m, {n_end} segments")
ok &= xmax_all <= xfree + 1e-9 and xmax_end >= xfree - 0.7*dx and n_end == 20
sys.exit(0 if ok else 1)
