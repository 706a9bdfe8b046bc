#!/usr/bin/python3
"""Checks the timeSeries case test. The flow is uniform, U = (u(t), 0, 0),
u piecewise linear through the written times (writeTimes.TIMES); a rigid
rod in a uniform flow translates with it (no rotation, no force), and the
Euler integrator gives x_n = x_0 + dt sum_{m<n} u(t_m) exactly. timeSeries
samples u(t_m) = (1-w) u_i + w u_i+1 between the bracketing times, so
the recorded centres must equal that sum to round-off: tolerance 1e-9 m
(the records carry 12 digits of positions ~1 m, the sum 400 roundoffs of
1e-16 m). The rods must not turn (|e - e_0| < 1e-12)."""
import sys

import numpy as np

runDir = sys.argv[1]
sys.path.insert(0, runDir)
from writeTimes import TIMES  # noqa: E402

tw = np.array([t for t, _ in TIMES], dtype=float)
uw = np.array([u for _, u in TIMES], dtype=float)
dt, Lx = 0.01, 2.0
failures = []
for mode in ("cellPoint", "cellCentreGradient"):
    data = np.loadtxt(f"{runDir}/fibers-{mode}/postProcessing/fiberCloud/0/orientations.dat")
    for fid in np.unique(data[:, 1]).astype(int):
        rows = data[data[:, 1] == fid]
        t, e, x = rows[:, 0], rows[:, 3:6], rows[:, 10].copy()
        x[1:] -= Lx*np.cumsum(np.round(np.diff(x)/Lx))
        n = np.rint(t/dt).astype(int)
        steps = np.arange(n.max())*dt
        ucum = np.concatenate(([0.0], np.cumsum(dt*np.interp(steps, tw, uw))))
        dev = np.max(np.abs(x - x[0] - ucum[n]))
        turn = np.max(np.abs(e - e[0]))
        print(f"{mode:>18} fiber {fid}: {len(t)} records to t = {t[-1]:g},"
              f" max |x - (x_0 + dt sum u(t_m))| = {dev:.2e} m, max |e - e_0| = {turn:.1e}")
        if dev > 1e-9:
            failures.append(f"{mode} fiber {fid}: centre off the time-interpolated flow by {dev:.2e} m")
        if turn > 1e-12:
            failures.append(f"{mode} fiber {fid}: the rod turned by {turn:.1e}")
        if len(t) < 401:
            failures.append(f"{mode} fiber {fid}: {len(t)} records, expected 401")
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("check.py: the sampled flow is the linear interpolation in time")
