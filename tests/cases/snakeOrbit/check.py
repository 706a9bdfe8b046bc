#!/usr/bin/python3
"""Checks the snakeOrbit case test: a fiber (rp 40, 16 segments, beadChain or
slenderBody) on the compression axis y of the planar extension
u = edot (x, -y, 0), with a half-sine bow of largest hinge angle
theta0 = 1e-6 rad, at 0.5 and 2 x the model's own predicted onset
(eta edot)_c of the linear analysis (tutorials/snakeOrbit/stability.py:
the linearised lateral equations of the discrete chain with the model's
drag and the compression that the flow induces, independent of the code).
The growth rate sigma_meas is the least-squares slope of ln(max hinge
angle) in orientations.dat over edot t >= 0.5 where the angle lies in
[1e-11, 1e-3] rad.

Checks and tolerances (per run):
- 0.5 x: sigma_meas < 0 (the bow decays); 2 x: sigma_meas > 0 (it grows).
- |sigma_meas - sigma| <= tol |sigma|, sigma the analysis' largest rate
  (continuous in time), tol = e_dt + e_fit + e_nl:
  e_dt = |sigma_dt/sigma - 1|, the integrator's error: sigma_dt is the
    rate of the analysis stepped with fiberFoam's scheme (AB2 with
    implicit bending, stability.imexRate) at the run's dt (edot dt =
    0.002): 1e-3..8e-3 here, first order in dt (the IMEX scheme is
    first order in the bending dynamics, docs/model.md "Time integration");
  e_fit = |sigma_fit/sigma_dt - 1|, the fit window's error: sigma_fit is
    the same fit applied to the analysis stepped from the same initial bow
    (snake.predictedRun), i.e. the contamination by the faster modes that
    have not yet decayed (their rates are 10..50 edot below sigma:
    ~1e-6 here);
  e_nl = 1e-5, the finite amplitude: the chain's terms beyond linear order
    are relative O((A/L)^2), with the bow A/L ~ theta N/pi^2 <= 1.6e-3 in
    the window, <= 3e-6.
- the sharper form: |sigma_meas/sigma_dt - 1| <= e_fit + e_nl (the
  analysis stepped with the code's own scheme leaves only the fit and the
  amplitude).
- max hinge angle <= theta0 (1 + g) (1 + e_nl) at 0.5 x: the initial
  perturbation plus the quasi-static deflection that the compression
  adds while the half-sine bow relaxes into the compressed first mode
  (more curved in the middle, where the compressive force is largest):
  g from the analysis stepped from the same bow (max over the run of its
  largest hinge angle over theta0, minus 1: 0.030 beadChain, 0.038
  slenderBody). There is no forced deflection beyond this: the rest shape
  is straight and the straight fiber on the axis is an equilibrium. (The
  static first-mode estimate 1/(1 - F/F_c) = 2 at F = F_c/2 is looser.)
- the chord stays on the axis, |e_x| <= 1e-9: the rigid rotation away
  from the axis grows from round-off (1e-16) at <= 2 edot, e^8 over the
  run, i.e. <= 3e-13 if the bow stays mirror-symmetric; a symmetry defect
  of the bead layout tilts it at O(theta0) = 1e-6.
Measured (this machine): |sigma_meas/sigma_dt - 1| <= 1e-6, all checks
pass with the e_dt term dominating.
"""
import os
import sys

import numpy as np

runDir = sys.argv[1]
sys.path.insert(0, runDir)          # the tutorial's snake.py, stability.py
import snake  # noqa: E402

E_NL = 1e-5
failures = []
for line in open(os.path.join(runDir, "runs.txt")):
    k = line.split()
    name, model, edot, tEnd, dt = k[0], k[1], float(k[3]), float(k[4]), float(k[5])
    factor = snake.ETA*edot/snake.onset(model)
    a = snake.readOrientations(os.path.join(runDir, name))
    t, ex, theta = a[:, 0], a[:, 3], a[:, 9]
    if abs(t[-1] - tEnd) > 1e-6*tEnd or len(np.unique(a[:, 1])) != 1:
        failures.append(f"{name}: the run did not reach {tEnd} s with one fiber")
        continue
    sMeas, window = snake.fitRate(t, theta, edot)
    every = int(round((t[1] - t[0])/dt))
    ts, amax, sigma, sDt = snake.predictedRun(model, edot, dt, tEnd, every)
    sFit, _ = snake.fitRate(ts, amax, edot)
    eDt = abs(sDt/sigma - 1)
    eFit = abs(sFit/sDt - 1)
    tol = eDt + eFit + E_NL
    rel = sMeas/sigma - 1
    print(f"{name}: {factor:.2f} x onset, edot {edot:.6g} 1/s, {window.sum()} records fitted:"
          f" sigma/edot measured {sMeas/edot:+.6f}, analysis {sigma/edot:+.6f},"
          f" with the run's dt {sDt/edot:+.6f}; measured/analysis - 1 = {rel:+.2e}"
          f" (tol {tol:.2e} = e_dt {eDt:.2e} + e_fit {eFit:.1e} + e_nl {E_NL:.0e}),"
          f" measured/(analysis at dt) - 1 = {sMeas/sDt - 1:+.1e}")
    if not np.isfinite(sMeas):
        failures.append(f"{name}: no fit window")
        continue
    if factor < 1 and not sMeas < 0:
        failures.append(f"{name}: below the onset the bow must decay, sigma {sMeas:g}")
    if factor > 1 and not sMeas > 0:
        failures.append(f"{name}: above the onset the bow must grow, sigma {sMeas:g}")
    if abs(rel) > tol:
        failures.append(f"{name}: sigma {sMeas:.6g} vs analysis {sigma:.6g}: {rel:+.2e} beyond {tol:.2e}")
    if abs(sMeas/sDt - 1) > eFit + E_NL:
        failures.append(f"{name}: sigma {sMeas:.6g} vs the analysis at the run's dt {sDt:.6g}:"
                        f" {sMeas/sDt - 1:+.2e} beyond e_fit + e_nl = {eFit + E_NL:.2e}")
    if factor < 1:
        g = amax.max()/snake.BOW - 1
        bound = snake.BOW*(1 + g)*(1 + E_NL)
        print(f"    largest hinge angle {theta.max():.9e} rad, bound theta0 (1 + g)(1 + e_nl)"
              f" = {bound:.9e} (g = {g:.4f})")
        if theta.max() > bound:
            failures.append(f"{name}: largest hinge angle {theta.max():.6e} above {bound:.6e}")
    print(f"    chord: max |e_x| = {np.abs(ex).max():.1e}")
    if np.abs(ex).max() > 1e-9:
        failures.append(f"{name}: the chord left the compression axis, |e_x| {np.abs(ex).max():.2e}")

if failures:
    print("\n".join(["FAILED:"] + failures))
    sys.exit(1)
print("snakeOrbit check: all passed")
