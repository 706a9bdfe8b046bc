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
   the bundle volume beyond |x| > 0.75 X(t) (X = a h0/h). The four
   settings start from the same bundles, so a step between two settings
   is estimated bundle by bundle: dE = sum_i w_i (e_i^A - e_i^B), e_i the
   share of bundle i beyond the line, w_i its volume share, with the
   standard error of the sampling of the N bundles,
   sigma^2 = N/(N - 1) sum w_i^2 (d_i - dE)^2 (smc.pairedDifference;
   bundles taken as independent; the spread of the steps over fiberSeed
   seeds 1, 2, 3 equals it: tutorial README.md).
   Asserted: particle tracing keeps E at its start value (item 1 implies
   it); the bundle centres of noContact follow the matrix (in a linear
   flow the mean of u over a straight fiber is u at its centre: to
   1e-6 a); the fibers lose edge volume against particle tracing beyond
   2 sigma (z > 2); friction holds the bundle centres back against
   contacts alone beyond 2 sigma of the paired centre lag; no step of the
   ordering tracer > noContact > contact > friction is reversed beyond
   2 sigma (z > -2). The ordering beyond 2 sigma at every step is printed,
   not asserted: contacts without friction are measured equal to no
   contacts (README.md of the tutorial: why).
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
N = rows["noContact"]
check(abs(N["lag"]) < 1e-6*P["a"],
      f"noContact: bundle centres follow the matrix (linear flow): lag"
      f" {N['lag']:.2e} m (< 1e-6 a)")
shown = True
for a_, b_ in zip(order, order[1:]):
    A_ = rows[a_]
    z = A_["z_next"]
    shown = shown and z > 2
    check(z > -2, f"{a_} -> {b_}: E {A_['E']:.4f} -> {rows[b_]['E']:.4f}, dE"
          f" {A_['dE_next']:.5f} +- {A_['sigma_next']:.5f} (paired), z {z:.2f}"
          f" (not reversed beyond 2 sigma)")
    print(f"MEASURED  {a_} -> {b_}: bundle centres held back by a further"
          f" {A_['dLag_next']:.3e} +- {A_['sigmaLag_next']:.1e} m")
T_ = rows["tracer"]
check(T_["z_next"] > 2, f"separation: the fibers lose edge volume against particle"
      f" tracing beyond 2 sigma: z {T_['z_next']:.2f} (paired)")
C_ = rows["contact"]
zl = C_["dLag_next"]/C_["sigmaLag_next"]
check(zl > 2, f"friction holds the bundle centres back against contacts alone:"
      f" {C_['dLag_next']:.3e} +- {C_['sigmaLag_next']:.1e} m, z {zl:.2f} (> 2)")
print(f"MEASURED  ordering tracer > noContact > contact > friction in E beyond"
      f" 2 sigma at every step: {'yes' if shown else 'no'} (not asserted)")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
