#!/usr/bin/env python3
"""Checks of the compressionMolding case test (tutorials/compressionMolding
-test: 290 bundles of 4 segments at 10 %, h0 9.6 mm -> 3.2 mm at 1 cm/s,
dt 5e-5 s).

1. Particle tracing is the exact advection. Every tracer (one segment of
   a bundle, its own fiber) keeps its length and its midpoint follows the
   squeeze flow's material points, x = x0 h0/h, y = y0, z = z0 h/h0. AB2
   has a global error of O((r dt)^2) relative, with r = |hdot|/h <= 3.1 1/s
   and dt = 5e-5 s: (r dt)^2 = 2.4e-8, times the stretch (x/a <= 3) and
   the strain (ln 3 ~ 1.1): about 1e-7 of a (measured 8.8e-8 at 33 %).
   The tolerance is 1e-6 of a, 10 times that.
2. The moving plates hold the bundles. With contacts, no hinge lies
   further beyond a plate, at h(t)/2 - a, than the guard's overlap bound
   (parsed from the log) at any write.
3. Alignment grows as coverage falls. For every setting, A_xx (in-plane,
   length-weighted) rises from each coverage to the next (100, 67, 50,
   33 %) by more than 2 sigma_A, sigma_A = std(p_x^2)/sqrt(N), N the
   number of bundles.
4. Fiber-matrix separation (plotSmc.py, separation.csv): E, the share of
   the bundle volume beyond |x| > 0.75 X(t) (X = a h0/h), has the
   binomial counting error sigma = sqrt(E (1 - E)/N). Asserted: particle
   tracing keeps E at its start value (item 1 implies it) and the fibers
   lose edge volume against it, E_noContact < E_tracer; and no step of the
   ordering tracer > noContact > contact > friction is reversed beyond
   2 sigma (z > -2). The ordering beyond 2 sigma at each step (z > 2) is
   printed, not asserted: at this size it is not reached (README.md of
   the tutorial, measured).
"""
import math
import re
import sys

import numpy as np

runDir = sys.argv[1]
sys.path.insert(0, runDir)
import setup  # noqa: E402
import smc  # noqa: E402

P = setup.PRESETS["test"]
failures = []


def check(ok, msg):
    print(("ok    " if ok else "FAIL  ") + msg)
    if not ok:
        failures.append(msg)


# 1. Tracer against the analytic advection
c0 = smc.readCloud(f"{runDir}/mold-tracer", smc.timeName(f"{runDir}/mold-tracer", 0))
for t, cov in smc.COVERAGES[1:]:
    c = smc.readCloud(f"{runDir}/mold-tracer", smc.timeName(f"{runDir}/mold-tracer", t))
    i0 = np.argsort(c0["fiberId"])
    i1 = np.argsort(c["fiberId"])
    s = smc.H0/smc.gap(t)
    x0 = c0["mid"][i0]
    exact = x0*np.array([s, 1, 1/s])
    err = np.abs(c["mid"][i1] - exact).max()/P["a"]
    dl = np.abs(c["length"][i1]/c0["length"][i0] - 1).max()
    check(len(i0) == len(i1) and err < 1e-6 and dl < 1e-12,
          f"tracer at {cov} %: midpoints vs x0 h0/h, z0 h/h0: {err:.2e} of a"
          f" (< 1e-6), lengths {dl:.1e} (< 1e-12)")

# 2. Plates
for s in ("contact", "friction"):
    case = f"{runDir}/mold-{s}"
    log = open(f"{case}/log.fiberFoam").read()
    bound = float(re.search(r"overlap bound ([0-9.eE+-]+) m", log).group(1))
    worst = -1.0
    for t, cov in smc.COVERAGES:
        c = smc.readCloud(case, smc.timeName(case, t))
        z = np.abs(np.concatenate([c["startHinge"][:, 2],
                   (c["startHinge"] + c["length"][:, None]*c["direction"])[:, 2]]))
        a = 0.5*c["diameter"].max()
        worst = max(worst, (z + a).max() - smc.gap(t)/2)
    check(worst <= bound, f"{s}: deepest reach beyond a plate {worst:.3e} m"
          f" (<= the overlap bound {bound:.3e} m)")

# 3. Alignment
for s in ("tracer", "noContact", "contact", "friction"):
    case = f"{runDir}/mold-{s}"
    A, sig = [], []
    for t, cov in smc.COVERAGES:
        c = smc.readCloud(case, smc.timeName(case, t))
        p = c["direction"][:, :2]
        px2 = p[:, 0]**2/(p**2).sum(axis=1)
        nb = len(px2)/P["nSeg"]
        A.append(smc.Axx(c))
        sig.append(px2.std()/math.sqrt(nb))
    steps = np.diff(A)
    check(bool((steps > 2*np.array(sig[1:])).all()),
          f"{s}: A_xx {' '.join(f'{v:.3f}' for v in A)} (100 -> 33 %), each"
          f" rise > 2 sigma_A ({max(sig):.3f})")

# 4. Separation
rows = {}
with open(f"{runDir}/separation.csv") as f:
    head = f.readline().strip().split(",")
    for line in f:
        r = dict(zip(head, line.strip().split(",")))
        rows[r["setting"]] = {k: float(v) for k, v in r.items() if k != "setting"}
order = ["tracer", "noContact", "contact", "friction"]
T = rows["tracer"]
check(abs(T["E"] - T["E0"]) < 1e-9,
      f"tracer keeps its edge share: E {T['E']:.4f} = start {T['E0']:.4f}")
check(rows["noContact"]["E"] < T["E"],
      f"separation: E noContact {rows['noContact']['E']:.4f} < E tracer {T['E']:.4f}")
shown = True
for a_, b_ in zip(order, order[1:]):
    A_, B_ = rows[a_], rows[b_]
    z = (A_["E"] - B_["E"])/math.hypot(A_["sigma"], B_["sigma"])
    check(z > -2, f"{a_} -> {b_}: E {A_['E']:.4f} -> {B_['E']:.4f}, z {z:.2f}"
          f" (not reversed beyond 2 sigma, sigma ~ {A_['sigma']:.4f})")
    shown = shown and z > 2
print(f"MEASURED  ordering beyond 2 sigma at every step: {'yes' if shown else 'no'}"
      " (not asserted)")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
