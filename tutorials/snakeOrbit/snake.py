#!/usr/bin/python3
"""Shared parts of the snakeOrbit tutorial and its case test
(tests/cases/snakeOrbit): the fiber and fluid of the set-up, the run plan
(one fiberFoam case per line), reading orientations.dat, the growth-rate
fit, and the prediction of that fit from the linear analysis
(stability.py) for the same initial bow, time step and fit window.

    snake.py plan [--full]     # the tutorial's runs: name model flow rate endTime deltaT writeInterval bow angle sigmaU breakage
    snake.py testPlan          # the case test's four compression runs
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import stability  # noqa: E402

# The set-up (fiber/constant/fiberCloudProperties, fiber/system/fiberSeedDict)
N = 16              # segments
RP = 40.0           # aspect ratio L/d
D = 0.01            # diameter [m]
E = 1e9             # Young's modulus [Pa]
ETA = 1000.0        # rho nu [Pa s]
MODELS = ("beadChain", "slenderBody")

# Compression runs: time step and length in units of the rate, the bow
EDOT_DT = 0.002     # edot dt
EDOT_T = 4.0        # edot t_end
BOW = 1e-6          # largest initial hinge angle [rad]
FIT_T0 = 0.5        # fit from edot t = 0.5 (the faster modes have decayed)
FIT_MAX = 1e-3      # ... while the largest hinge angle is below 1e-3 rad
FIT_MIN = 1e-11     # ... and above 1e-11 rad (1e5 x the round-off of p)

# Shear runs: ratios to Forgacs-Mason, time step, length, bow, start angle
SHEAR_RATIOS = (0.5, 1, 2, 5, 10, 20, 40)
SHEAR_RATIOS_FULL = (0.5, 0.75, 1, 1.5, 2, 3, 5, 7, 10, 14, 20, 28, 40, 60)
GDOT_DT = 0.005
GDOT_T = 100.0      # > half a Jeffery period (beadChain 89, slenderBody 81)
SHEAR_BOW = 1e-4
SHEAR_ANGLE = 0.0   # along the flow
SHEAR_WRITES = 100  # shapes written over the run


def etaGdotCrit():
    """Forgacs-Mason (eta gdot)_crit [Pa]."""
    return stability.forgacsMason(RP, E)


_onsets = {}


def onset(model):
    """eta edot [Pa] of the first bending mode's zero growth (the analysis)."""
    if model not in _onsets:
        _onsets[model] = stability.onset(model, N, RP, D, ETA, E)
    return _onsets[model]


def fmRatio(etaEdot):
    """The compression axis of a shear gdot has the rate gdot/2: ratio of
    eta (2 edot) to Forgacs-Mason's (eta gdot)_crit."""
    return 2*etaEdot/etaGdotCrit()


def compressionRun(model, factor, tag=None):
    """One run line at factor x the model's own predicted onset."""
    edot = factor*onset(model)/ETA
    dt = EDOT_DT/edot
    name = tag or f"compression-{model}-{factor:.4g}"
    return (name, model, "planarExtension", f"{edot:.12g}",
            f"{EDOT_T/edot:.12g}", f"{dt:.12g}", f"{EDOT_T/edot:.12g}", f"{BOW:g}", "90", "1e15", "none")


def shearRun(model, ratio, sigmaU="1e15", breakage="none", tag=None):
    gdot = ratio*etaGdotCrit()/ETA
    name = tag or f"shear-{model}-{ratio:g}"
    return (name, model, "simpleShear", f"{gdot:.12g}", f"{GDOT_T/gdot:.12g}",
            f"{GDOT_DT/gdot:.12g}", f"{GDOT_T/gdot/SHEAR_WRITES:.12g}", f"{SHEAR_BOW:g}", f"{SHEAR_ANGLE:g}", sigmaU, breakage)


COMPRESSION_FACTORS = (0.5, 0.9, 0.97, 1.03, 1.1, 2)
COMPRESSION_FACTORS_FULL = (0.25, 0.5, 0.7, 0.8, 0.9, 0.95, 0.97, 0.99, 1.01,
                            1.03, 1.05, 1.1, 1.25, 1.5, 2, 3, 4)
# the breakage run: shear at 10 x Forgacs-Mason (beadChain, the model to
# trust for buckling), with the strength that puts theta_c = 2 sigmaU l/(E d)
# at BREAK_THETA, above the rigid orbits' angles and below the snake's
BREAK_RATIO = 10
BREAK_THETA = 0.1


def breakSigmaU():
    l = RP*D/N
    return BREAK_THETA*E*D/(2*l)


def plan(full=False):
    runs = []
    for m in MODELS:
        for f in (COMPRESSION_FACTORS_FULL if full else COMPRESSION_FACTORS):
            runs.append(compressionRun(m, f))
        for r in (SHEAR_RATIOS_FULL if full else SHEAR_RATIOS):
            runs.append(shearRun(m, r))
    runs.append(shearRun("beadChain", BREAK_RATIO, f"{breakSigmaU():.12g}",
                         "criticalAngle", tag=f"breakage-beadChain-{BREAK_RATIO:g}"))
    return runs


def testPlan():
    return [compressionRun(m, f, tag=f"compression-{m}-{f:g}")
            for m in MODELS for f in (0.5, 2)]


def readOrientations(case):
    """t, maxHingeAngle, e (end-to-end unit vector) of fiber 0 ... and the
    other fibers' ids (pieces after breakage)."""
    path = f"{case}/postProcessing/fiberCloud/0/orientations.dat"
    a = np.loadtxt(path, ndmin=2)
    return a


def fitRate(t, theta, edot):
    """Least-squares slope of ln(max hinge angle) over the fit window."""
    m = (t*edot >= FIT_T0) & (theta < FIT_MAX) & (theta > FIT_MIN)
    if m.sum() < 10:
        return math.nan, m
    return np.polyfit(t[m], np.log(theta[m]), 1)[0], m


def initialAngles():
    """The hinge angles that makeFiber.py writes (largest BOW)."""
    L = RP*D
    l = L/N
    return np.array([BOW*math.sin(math.pi*j*l/L) for j in range(1, N)])


def predictedRun(model, edot, dt, tEnd, every):
    """The linear analysis stepped with fiberFoam's scheme (AB2 with
    implicit bending, the first step Euler) from makeFiber.py's bow:
    times and the largest hinge angle, every `every` steps; also the
    continuous rate sigma and the scheme's rate."""
    Gf, Gb, _ = stability.rateMatrices(model, N, RP, D, ETA, E, edot)
    n = Gf.shape[0]
    Id = np.eye(n)
    Minv = np.linalg.inv(Id - dt*Gb)
    th = initialAngles()
    prev = None
    steps = int(round(tEnd/dt))
    ts, amax = [0.0], [np.abs(th).max()]
    for k in range(steps):
        rf = Gf @ th
        rx = rf if prev is None else 1.5*rf - 0.5*prev
        dr = Minv @ (Gb @ (th + dt*rx)) if prev is not None else Minv @ (Gb @ (th + dt*rf))
        prev = rf
        th = th + dt*(rx + dr)
        if (k + 1) % every == 0:
            ts.append((k + 1)*dt)
            amax.append(np.abs(th).max())
    sigma = max(np.linalg.eigvals(Gf + Gb).real)
    return np.array(ts), np.array(amax), sigma, stability.imexRate(Gf, Gb, dt)


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "plan":
        for r in plan("--full" in sys.argv):
            print(" ".join(r))
    elif len(sys.argv) > 1 and sys.argv[1] == "testPlan":
        for r in testPlan():
            print(" ".join(r))
    else:
        print(__doc__)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
