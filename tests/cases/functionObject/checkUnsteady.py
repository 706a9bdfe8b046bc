#!/usr/bin/python3
"""Checks the unsteady part of the functionObject test (unsteady.py): one
rigid rod in the uniform flow u(t) = U0 + A sin(omega t) of pimpleFoam,
advanced by the fiberCloud function object with flowProvider live (AB2),
x(t) exact = x0 + U0 t + (A/omega)(1 - cos omega t).

Error analysis (the rod moves with the sampled u: x' = u(t); records at
the solver times t_n; Delta(t) = u'(t) - u'(0)):
- AB2 with the flow at the step's start (live: the old level, no lag),
  step h, first step Euler (no history): the local error of
  x_{n+1} - x_n = h (3/2 u_n - 1/2 u_{n-1}) against the integral is
  -(5/12) h^3 u'', the Euler start -(h^2/2) u'(0), so
      e(t) = -h^2 [ (5/12) Delta(t) + u'(0)/2 ] + O(h^3).
  (The lag of the previous build, u(t_n+1) for the step from t_n, gave
  e = h (u(t) - u(0)) + O(h^2): first order.)
- Sub-cycled, solver step dt, N sub-steps h = dt/N: the sub-steps sample
  the flow linear in time between the solver levels; the interpolant's
  integral over a solver step exceeds the flow's by (dt^3/12) u'', and AB2
  is exact on a linear flow except where its history spans a solver time
  (the interpolant's slope changes there by ~dt u'': -(h^2/2) times the
  change), so with the Euler start
      e_sub(t) = (dt^2/12) Delta(t) - (h^2/2) u'(t) + O(dt^3).
Tolerances: the next order is relative O(omega dt) (each further term has
one more derivative of the sine, a factor omega, and one more power of the
step): a run's error curve must match its prediction to 3 omega dt of the
prediction's maximum; the observed order from the maxima at h and h/2 is
p = 2 + log2((1 + c h)/(1 + c h/2)) ~ 2 + c h/(2 ln 2) with |c| <= omega,
asserted |p - 2| < 3 omega h_max/(2 ln 2) = 0.136. The flow itself is
uniform to < 1e-11 m/s where the rod is (unsteady.py), the records carry
12 digits (1e-11 m): 1e-9 m is added to every tolerance."""
import math
import sys

import numpy as np

runDir = sys.argv[1]
sys.path.insert(0, runDir)
import unsteady as U  # noqa: E402

W = U.OMEGA
du = lambda t: U.A*W*np.cos(W*t)  # noqa: E731


def run(name):
    d = np.loadtxt(f"{runDir}/{name}/postProcessing/fiberCloud/0/orientations.dat")
    t, x = d[:, 0], d[:, 10]
    return t, x - np.array([U.exact(s) for s in t]), x


def predN1(t, h):
    """(valid from the first step on: 0 at t = 0)"""
    return np.where(t > 0, -h*h*(5/12*(du(t) - du(0)) + du(0)/2), 0)


def predSub(t, dt, h):
    return np.where(t > 0, dt*dt/12*(du(t) - du(0)) - h*h/2*du(t), 0)


failures = []
hs = [0.04, 0.02, 0.01]
emax = []
for h in hs:
    t, e, _ = run(f"u{h:g}")
    p = predN1(t, h)
    dev = np.max(np.abs(e - p))
    tol = 3*W*h*np.max(np.abs(p)) + 1e-9
    emax.append(np.max(np.abs(e)))
    print(f"deltaT {h:g}, no sub-cycles: max |x - x_exact| = {emax[-1]:.4e} m,"
          f" predicted {np.max(np.abs(p)):.4e}; max |e - e_pred| = {dev:.2e} (tol {tol:.2e})")
    if len(t) != round(U.END/h) + 1 or abs(t[-1] - U.END) > 1e-9:
        failures.append(f"deltaT {h}: {len(t)} records to t = {t[-1]}")
    if dev > tol:
        failures.append(f"deltaT {h}: error curve off its AB2 prediction by {dev:.2e} > {tol:.2e}")
orders = [math.log2(emax[i]/emax[i + 1]) for i in range(len(hs) - 1)]
tolP = 3*W*hs[0]/(2*math.log(2))
print("observed orders " + ", ".join(f"{p:.4f}" for p in orders) + f" (2 +- {tolP:.3f})")
for p in orders:
    if abs(p - 2) > tolP:
        failures.append(f"observed order {p:.3f}, expected 2 +- {tolP:.3f} (AB2 on the flow at the step's start)")

dt, N = 0.04, 4
h = dt/N
t, es, xs = run("s0.04x4")
_, e0, x0 = run("u0.04")
_, er, xr = run("u0.01")
xr = xr[::N]
ps = predSub(t, dt, h)
dev = np.max(np.abs(es - ps))
tol = 3*W*dt*np.max(np.abs(ps)) + 1e-9
print(f"deltaT {dt:g}, nSubCycles {N}: max |x - x_exact| = {np.max(np.abs(es)):.4e} m, predicted"
      f" {np.max(np.abs(ps)):.4e}; max |e - e_pred| = {dev:.2e} (tol {tol:.2e})")
if dev > tol:
    failures.append(f"sub-cycled: error curve off its prediction by {dev:.2e} > {tol:.2e}")
# Against the run whose solver step is dt/N: the difference is the time
# interpolation's, (dt^2 - h^2)/12 Delta(t)
dRef = xs - xr
pRef = (dt*dt - h*h)/12*(du(t) - du(0))
devRef = np.max(np.abs(dRef - pRef))
tolRef = 3*W*dt*np.max(np.abs(pRef)) + 1e-9
d0 = x0 - xr
print(f"  vs the run at deltaT {h:g}: max |x_sub - x_ref| = {np.max(np.abs(dRef)):.3e} m (predicted"
      f" {np.max(np.abs(pRef)):.3e}, off by {devRef:.1e}, tol {tolRef:.1e});"
      f" without sub-cycles max |x_0.04 - x_ref| = {np.max(np.abs(d0)):.3e} m")
if devRef > tolRef:
    failures.append(f"sub-cycled vs deltaT {h}: {devRef:.2e} off the predicted difference > {tolRef:.2e}")
if not np.max(np.abs(dRef)) < np.max(np.abs(d0)):
    failures.append("the sub-cycled run is not closer to the fine run than the non-sub-cycled one")
# Direction: sub-cycled minus non-sub-cycled, predicted e_sub - e_0, must
# have the predicted sign where the prediction is largest
pDiff = ps - predN1(t, dt)
k = np.argmax(np.abs(pDiff))
print(f"  x_sub - x_0 at t = {t[k]:g}: {xs[k] - x0[k]:+.3e} m, predicted {pDiff[k]:+.3e} m")
if np.sign(xs[k] - x0[k]) != np.sign(pDiff[k]) or abs(xs[k] - x0[k] - pDiff[k]) > 3*W*dt*abs(pDiff[k]) + 1e-9:
    failures.append(f"sub-cycled - non-sub-cycled at t = {t[k]}: {xs[k] - x0[k]:+.3e}, predicted {pDiff[k]:+.3e}")

# maxFiberDeltaT 0.01 at deltaT 0.04 is nSubCycles 4
a = open(f"{runDir}/s0.04x4/postProcessing/fiberCloud/0/orientations.dat").read()
b = open(f"{runDir}/m0.04/postProcessing/fiberCloud/0/orientations.dat").read()
if a != b:
    failures.append("maxFiberDeltaT 0.01 at deltaT 0.04 differs from nSubCycles 4")
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("checkUnsteady.py: live samples the flow at the fibers' times; sub-cycling as predicted")
