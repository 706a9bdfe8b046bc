#!/usr/bin/python3
"""Checks the poiseuilleInterpolation case test: two rigid rods (rp 10,
d 0.01 m, L 0.1 m, one segment, slenderBody nGauss 2) at y0 = +-0.5 in
plane Poiseuille flow u = 1 - y^2 (|gdot(y0)| = 1, u'' = -2), written
exactly at the cell centres of meshes with h = 2/N, N = 11, 23, 47. N = 3
mod 4 puts y0 a quarter cell from its cell centre y_c on every mesh,
y0 - y_c = -+h/4, so each error below is a fixed multiple of a power of h.

Exact flow: the quadratic part of u about the rod centre is even along
the rod and exerts no torque, so the rod turns with Jeffery's period at
the local shear, T |gdot| = 2 pi (re + 1/re), re = 1.24 rp/sqrt(ln rp),
and its centre moves at the mean of u over the Gauss points,
v = u(y0) + (u''/2)(L^2/12) e_y^2 = 0.75 - (L^2/12) e_y^2.

cellCentreGradient (derived): u(x) = u_c + L_c (x - x_c) with Gauss-linear
grad(U) exact at the centre for a quadratic field: the rod sees a linear
flow of shear u'(y_c) = -2 y_c, error u''(y0 - y_c) = -+h/2 relative to 1:
the period is T/(1 + h/2), rel. error -(h/2)/(1 + h/2), ORDER 1, and the
centre moves at u(y0) - u'' (h/4)^2/2 = 0.75 + h^2/16 (no L^2 term: the
flow is linear). Asserted: periods within 1e-4 of that prediction (AB2
phase error ~ (5/12)(gdot dt)^2 = 4e-5, crossing interpolation ~1e-5),
observed order within 1 +- 0.5, drift velocity within 2e-5 m/s of the
prediction.

cellPoint (derived): tet-linear interpolation of a quadratic between the
exact centre value and point values that average the four neighbouring
cells (u + u'' h^2/8): velocity error O(h^2) at every point, a mesh-
periodic pattern; the local shear inside one tet is off by O(h) but with
zero mean over a cell, and the rod (aligned with x most of the orbit,
carried through many cells) averages it: the period error is O(h^2) or
smaller (not a clean power: what is left of the averaging), the drift
velocity error is O(h^2) with a fixed constant (y0 at a fixed fraction of
the cell, the x positions sampled uniformly as the rod moves). Asserted:
drift-velocity observed order within 2 +- 0.5, |period error| < 1e-3 and
below a tenth of cellCentreGradient's on every mesh.

The speed ratio of the two modes (200 fibers of 4 segments, 200 steps on
the N = 47 mesh) is printed, not asserted."""
import math
import re
import sys

import numpy as np

runDir = sys.argv[1]
sys.path.insert(0, sys.argv[2] if len(sys.argv) > 2 else
                f"{runDir}/../../../../../tutorials/jefferyOrbit")
import orbits  # noqa: E402

Ns = (11, 23, 47)
L, tEnd, Lx = 0.1, 45.0, 2.0
_, Tth = orbits.theory("slenderBody", 10)
failures = []


def order(hs, errs):
    return np.polyfit(np.log(hs), np.log(np.abs(errs)), 1)[0]


res = {}
for mode in ("cellPoint", "cellCentreGradient"):
    for n in Ns:
        h = 2.0/n
        rec = orbits.readRecords(f"{runDir}/fibers-{n}-{mode}")
        for fid, (t, e, angle, c) in rec.items():
            T = orbits.period(t, e[:, 0])
            if T is None:
                failures.append(f"{mode} N {n} fiber {fid}: fewer than two flips")
                continue
            x = c[:, 0].copy()
            jumps = np.round(np.diff(x)/Lx)
            x[1:] -= Lx*np.cumsum(jumps)
            exact = np.trapz(0.75 - L**2/12*e[:, 1]**2, t)
            du = (x[-1] - x[0] - exact)/(t[-1] - t[0])
            res[(mode, n, fid)] = (h, T/Tth - 1, du)
            print(f"{mode:>18} N {n:2d} fiber {fid}: T = {T:.6f} (Jeffery {Tth:.6f}),"
                  f" rel {T/Tth - 1:+.3e}; drift velocity error {du:+.3e} m/s")

for fid in (0, 1):
    hs = np.array([2.0/n for n in Ns])
    cg = np.array([res[("cellCentreGradient", n, fid)][1] for n in Ns])
    cgu = np.array([res[("cellCentreGradient", n, fid)][2] for n in Ns])
    cp = np.array([res[("cellPoint", n, fid)][1] for n in Ns])
    cpu = np.array([res[("cellPoint", n, fid)][2] for n in Ns])
    pred = -(hs/2)/(1 + hs/2)
    p_cg, p_cpu = order(hs, cg), order(hs, cpu)
    print(f"fiber {fid}: cellCentreGradient period error order {p_cg:.3f} (expected 1),"
          f" vs prediction -(h/2)/(1+h/2): max dev {np.max(np.abs(cg - pred)):.1e};"
          f" cellPoint drift-velocity order {p_cpu:.3f} (expected 2),"
          f" period errors {', '.join(f'{v:+.1e}' for v in cp)}")
    if abs(p_cg - 1) > 0.5:
        failures.append(f"fiber {fid}: cellCentreGradient order {p_cg:.3f}, expected 1 +- 0.5")
    if np.max(np.abs(cg - pred)) > 1e-4:
        failures.append(f"fiber {fid}: cellCentreGradient period errors {cg} vs predicted {pred}")
    # The rod's own L^2 term is absent in the linear field: compare the
    # drift with h^2/16 plus that term (the exact flow's mean L^2 e_y^2/12)
    for n, v in zip(Ns, cgu):
        t, e = orbits.readRecords(f"{runDir}/fibers-{n}-cellCentreGradient")[fid][:2]
        l2 = np.trapz(L**2/12*e[:, 1]**2, t)/(t[-1] - t[0])
        want = (2.0/n)**2/16 + l2
        if abs(v - want) > 2e-5:
            failures.append(f"fiber {fid} N {n}: cellCentreGradient drift velocity error"
                            f" {v:.3e}, predicted h^2/16 + L^2<e_y^2>/12 = {want:.3e}")
    if abs(p_cpu - 2) > 0.5:
        failures.append(f"fiber {fid}: cellPoint drift-velocity order {p_cpu:.3f},"
                        " expected 2 +- 0.5")
    for n, a, b in zip(Ns, cp, cg):
        if abs(a) > 1e-3 or abs(a) > 0.1*abs(b):
            failures.append(f"fiber {fid} N {n}: cellPoint period error {a:+.2e}"
                            f" (limit 1e-3 and a tenth of cellCentreGradient's {b:+.2e})")

wall = {}
for mode in ("cellPoint", "cellCentreGradient"):
    text = open(f"{runDir}/bench-{mode}/log.fiberFoam").read()
    found = re.findall(r"wall time per step ([0-9.eE+-]+) s", text)
    if not found:
        failures.append(f"bench-{mode}: no wall time in log.fiberFoam")
        continue
    wall[mode] = float(found[-1])
if len(wall) == 2:
    print(f"speed (200 fibers x 4 segments, slenderBody nGauss 2, N 47 mesh):"
          f" cellPoint {wall['cellPoint']*1e3:.2f} ms/step, cellCentreGradient"
          f" {wall['cellCentreGradient']*1e3:.2f} ms/step, ratio"
          f" {wall['cellPoint']/wall['cellCentreGradient']:.2f}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("check.py: orders and errors within tolerance")
