#!/usr/bin/python3
"""case/bucklingRate: the trade study's buckling scene at small size
(benchmarks/tradeStudy/scenes/bucklingScene.py, docs/tradeStudy.md): a
straight fiber on the compression axis of planar extension, bent into the
C-mode of the discrete chain's linear analysis (tutorials/snakeOrbit/
stability.py, independent of the code), must grow at the rate that the
analysis predicts for the run's scheme and step.

Runs: beadChain, 16 segments, 2 x onset, AB2 with implicit bending at edot
dt 0.004 and 0.002; beadChain, 4 segments, AB2 with explicit bending at
edot dt 0.01; slenderBody, 16 segments, 2 x onset, edot dt 0.004.

Checks, per run:
- |sigma_run - sigma_scheme|/|sigma| < 1e-6, sigma_scheme the analysis
  stepped with the run's scheme, dt, seed and fit window. What separates
  a correct run from it is the nonlinearity, O(theta_max^2) = 1.2e-8 at
  the largest hinge angle of 1.1e-4 rad, and the round-off (measured: 1e-8
  and below); a drag, a bending stiffness or a hinge force off by 1e-5
  moves sigma by about as much.
- the run's error against the continuous eigenvalue, |sigma_run/sigma - 1|,
  is the scheme's own to 1e-6; with implicit bending first order (the two
  implicit runs' errors in the ratio 2 within 1 %: the scheme's own
  second-order term makes it 2.010), with explicit AB2 that of AB2's
  principal root z of z^2 = (1 + 3a/2) z - a/2, a = h sigma: ln(z)/a - 1
  (-(5/12) a^2 + O(a^3)), to 1e-6.
And the onset (beadChain, edot dt 0.004): the zero of the rates at 0.98
and 1.02 x the analysis' onset within 1e-5 of it (the schemes' onset is
exact; what is left is the linear interpolation of the step's rate error,
measured 3e-6 at this step)."""
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.join(here, "..", "..", "..")
sys.path.insert(0, os.path.join(root, "benchmarks", "tradeStudy"))
sys.path.insert(0, os.path.join(root, "benchmarks", "tradeStudy", "scenes"))
import bucklingScene  # noqa: E402

work = sys.argv[1]
scene = bucklingScene.Buckling()
failures = []
runs = {
    "AB2-implicit 0.004": dict(model="beadChain", N=16, factor=2.0, h=0.004,
                               integrator="AB2", implicit=True),
    "AB2-implicit 0.002": dict(model="beadChain", N=16, factor=2.0, h=0.002,
                               integrator="AB2", implicit=True),
    "AB2-explicit 0.01": dict(model="beadChain", N=4, factor=2.0, h=0.01,
                              integrator="AB2", implicit=False),
    "slenderBody 0.004": dict(model="slenderBody", N=16, factor=2.0, h=0.004,
                              integrator="AB2", implicit=True),
}
err = {}
for k, (name, s) in enumerate(runs.items()):
    r = scene.run(os.path.join(work, f"run{k}"), s)
    if not r["ok"]:
        failures.append(f"{name}: {r['message']}")
        continue
    dev = abs(r["rate"] - r["scheme"])/abs(r["sigma"])
    err[name] = r["error"]
    print(f"{name}: sigma_run/sigma - 1 = {r['rate']/r['sigma'] - 1:+.6e}, scheme "
          f"{r['scheme']/r['sigma'] - 1:+.6e}, |run - scheme|/sigma = {dev:.2e}")
    if not dev < 1e-6:
        failures.append(f"{name}: the run's rate is {dev:.3g} off the scheme's (limit 1e-6)")
    if not abs(r["error"] - r["predicted"]) < 1e-6:
        failures.append(f"{name}: error {r['error']:.6g} against the predicted "
                        f"{r['predicted']:.6g}")
if len(err) == len(runs):
    ratio = err["AB2-implicit 0.004"]/err["AB2-implicit 0.002"]
    print(f"implicit bending: error ratio on halving dt {ratio:.4f} (first order: 2)")
    if abs(ratio/2 - 1) > 0.01:
        failures.append(f"implicit bending: error ratio {ratio:.4g}, not first order")
    e4 = 2*bucklingScene.onset("beadChain", 4)
    a = 0.01*bucklingScene.analysis("beadChain", 4, e4)[2]/(e4/bucklingScene.ETA)
    b = 1 + 1.5*a
    z = 0.5*(b + math.sqrt(b*b - 2*a))
    root = abs(math.log(z)/a - 1)
    print(f"explicit AB2: error {err['AB2-explicit 0.01']:.6e}, |ln(z)/(h sigma) - 1| = "
          f"{root:.6e}, (5/12)(h sigma)^2 = {5/12*a*a:.6e}")
    if abs(err["AB2-explicit 0.01"] - root) > 1e-6:
        failures.append("explicit AB2: the error is not that of AB2's principal root")
r = scene.run(os.path.join(work, "onset"), dict(model="beadChain", N=16, h=0.004,
                                                integrator="AB2", implicit=True, onset=True))
if not r["ok"]:
    failures.append(f"onset: {r['message']}")
else:
    print(f"onset: {r['message']}; |onset_run/onset - 1| = {r['error']:.2e}")
    if not r["error"] < 1e-5:
        failures.append(f"onset off by {r['error']:.3g} (limit 1e-5)")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
