"""Jeffery-orbit helpers shared by plotOrbits.py and the case test
tests/cases/jefferyOrbit/check.py (MODEL.md "Jeffery orbits"):
simple shear u = (gdot y, 0, 0), phi the in-plane angle from the flow
axis x; a rigid fiber started along x turns with
    tan phi = -(1/re) tan(2 pi t/T),  T gdot = 2 pi (re + 1/re),
and its orientation repeats every T/2."""
import csv
import math
import re

import numpy as np


def beadChainPeriod(nBeads, gdot=1.0):
    """T = sqrt(2) pi (N^2+3)/sqrt(N^2+1)/gdot (N beads, MODEL.md beadChain)"""
    n2 = float(nBeads)**2
    return math.sqrt(2)*math.pi*(n2 + 3)/math.sqrt(n2 + 1)/gdot


def beadChainRe(nBeads):
    """Effective aspect ratio of N beads: re = sqrt((N^2+1)/2)"""
    return math.sqrt((nBeads**2 + 1)/2)


def coxRe(rp):
    """Cox: re = 1.24 rp/sqrt(ln rp)"""
    return 1.24*rp/math.sqrt(math.log(rp))


def jefferyPeriod(re, gdot=1.0):
    return 2*math.pi*(re + 1/re)/gdot


def theory(model, rp, gdot=1.0):
    """(re, T) of a rigid straight fiber of aspect ratio rp"""
    if model == "beadChain":
        n = max(1, round(rp))      # N_b = round(L/d) beads per fiber
        return beadChainRe(n), beadChainPeriod(n, gdot)
    re = coxRe(rp)
    return re, jefferyPeriod(re, gdot)


def jefferyPhi(t, re, T):
    """Unwrapped phi(t) of a fiber started at phi = 0"""
    w = 2*math.pi*np.asarray(t)/T
    return np.unwrap(np.arctan2(-np.sin(w), re*np.cos(w)))


def readDiameter(case):
    """csvCoeffs/diameter of the case's system/fiberSeedDict"""
    text = open(f"{case}/system/fiberSeedDict").read()
    return float(re.search(r"diameter\s+([-+0-9.eE]+)\s*;", text).group(1))


def readFibers(case):
    """{fiberId: contour length} from the case's constant/fibers.csv"""
    hinges = {}
    with open(f"{case}/constant/fibers.csv") as f:
        for row in csv.reader(line for line in f if not line.startswith('#')):
            if not row or row[0] == 'fiberId':
                continue
            hinges.setdefault(int(row[0]), []).append([float(v) for v in row[1:4]])
    return {i: sum(math.dist(h[k], h[k + 1]) for k in range(len(h) - 1))
            for i, h in hinges.items()}


def readOrientations(case, cloud="fiberCloud", start="0"):
    """{fiberId: (t, e, maxHingeAngle)} from fiberFoam's orientation records"""
    return {i: r[:3] for i, r in readRecords(case, cloud, start).items()}


def readRecords(case, cloud="fiberCloud", start="0"):
    """{fiberId: (t, e, maxHingeAngle, centre)} from the orientation records"""
    data = np.loadtxt(f"{case}/postProcessing/{cloud}/{start}/orientations.dat",
                      comments="#")
    out = {}
    for i in np.unique(data[:, 1]).astype(int):
        rows = data[data[:, 1] == i]
        out[i] = (rows[:, 0], rows[:, 3:6], rows[:, 9], rows[:, 10:13])
    return out


def crossings(t, ex):
    """Times where e_x changes sign, linearly interpolated"""
    out = []
    for k in range(1, len(t)):
        if (ex[k] < 0) != (ex[k - 1] < 0):
            out.append(t[k] - (t[k] - t[k - 1])*ex[k]/(ex[k] - ex[k - 1]))
    return out


def period(t, ex):
    """T = 2 x (mean spacing of the e_x sign changes), None if < 2"""
    c = crossings(t, ex)
    if len(c) < 2:
        return None
    return 2*(c[-1] - c[0])/(len(c) - 1)


def phi(e):
    """Unwrapped in-plane angle of the end-to-end vectors e (n x 3)"""
    return np.unwrap(np.arctan2(e[:, 1], e[:, 0]))
