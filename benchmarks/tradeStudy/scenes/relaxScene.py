"""Trade-study scene: the relaxation of a bent fiber back to straight in
quiescent fluid, against the linear analysis of the discrete chain
(tutorials/snakeOrbit/stability.py, written from docs/model.md and
independent of the code: theta' = G_bend theta at zero flow).

One slenderBody fiber, rp 40 (d 0.01 m, L 0.4 m), eta 1000 Pa s, E 1e9
Pa, bent into the slowest bending mode of the chain (the eigenvector v1
of G_bend with the eigenvalue lambda1 nearest 0, largest hinge angle 1e-3
rad: linear to 1e-6), in the analytic uniform flow U = 0, to t = 3
|lambda1|^-1. The mode keeps its shape, so the largest hinge angle decays
as theta0 exp(lambda1 t). Error: max over the records of |theta_max(t) -
theta0 exp(lambda1 t)|/theta0. Knob: the time step in units of 1/|lambda1|,
for AB2 with implicit bending (IMEX), Euler with implicit bending, the
iterated BDF2 (integrator bdf2), and (4
segments, where the explicit limit allows it) AB2 and Euler with explicit
bending. CPU per unit "strain" here: per 1/|lambda1|."""
import math
import os
import sys

import numpy as np

import foamCase as fc

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "tutorials", "snakeOrbit"))
import stability  # noqa: E402

RP, D, ETA, E = 40, 0.01, 1000.0, 1e9
THETA0 = 1e-3


def slowestMode(N):
    _, Gb, _ = stability.rateMatrices("slenderBody", N, RP, D, ETA, E, 0.0)
    ev, vec = np.linalg.eig(Gb)
    k = int(np.argmax(ev.real))
    v = np.real(vec[:, k])
    return float(ev[k].real), v/np.max(np.abs(v)), float(np.min(ev.real))


def bentChain(N, theta):
    """Hinge positions of a chain with hinge angles theta (in the x-y
    plane), centred at the origin"""
    L = RP*D
    l = L/N
    phi = np.concatenate(([0.0], np.cumsum(theta)))
    phi -= phi.mean()
    x = [np.zeros(3)]
    for p in phi:
        x.append(x[-1] + l*np.array([math.sin(p), math.cos(p), 0.0]))
    x = np.array(x)
    return x - x.mean(axis=0)


class Relax:
    name = "relax"

    def knobs(self, quick):
        out = []
        fs = (0.2, 0.1, 0.05) if quick else (0.2, 0.1, 0.05, 0.025)
        for integ, tag in (("adamsBashforth2", "AB2"), ("euler", "Euler")):
            for f in fs:
                out.append(("deltaT", f"{tag}-implicit {f:g}",
                            dict(N=16, f=f, integrator=integ, implicit=True)))
        # iterated BDF2 (moments at the new state; the implicit switch is
        # not used by it)
        for f in fs:
            out.append(("deltaT", f"BDF2 {f:g}",
                        dict(N=16, f=f, integrator="bdf2", implicit=True)))
        # explicit (4 segments): the guard's limit is dt |lambda1| = 0.054
        # (AB2; 0.108 for Euler)
        for integ, tag in (("adamsBashforth2", "AB2"), ("euler", "Euler")):
            for f in (0.1, 0.05, 0.025, 0.0125, 0.00625):
                out.append(("deltaT", f"{tag}-explicit {f:g}",
                            dict(N=4, f=f, integrator=integ, implicit=False)))
        return out

    def run(self, work, s):
        N = s["N"]
        lam1, v1, lamMax = slowestMode(N)
        tau = 1/abs(lam1)
        dt, end = s["f"]*tau, 3*tau
        chain = bentChain(N, THETA0*v1)

        def write(case):
            h = 0.3
            fc.boxMesh(case, (-h, -h, -h), (h, h, h), (3, 3, 3))
            fc.seedDict(case, D)
            fc.fibersCsv(case, [chain])
            fc.properties(case, {
                "material": {"rho": 1000.0, "E": E, "sigmaU": 1e30},
                "hydrodynamics": {"model": "slenderBody"},
                "flowProvider": {"model": "analytic",
                                 "analyticCoeffs": {"flow": "uniform", "U": "(0 0 0)",
                                                    "nu": ETA/1000}},
                "integrator": {"model": s["integrator"]},
                "bending": {"model": "linearHinge",
                            "linearHingeCoeffs": {"implicit": s["implicit"]}},
                "logInterval": 100000,
                "orientationInterval": 1})
        r = fc.Run(work, dt, end, write).run()
        if r["ok"]:
            t, _, th = fc.readOrientations(work)[0]
            ref = THETA0*np.exp(lam1*t)
            r["error"] = float(np.max(np.abs(th - ref))/THETA0)
        r.update(measure="max |theta - theta0 exp(lambda1 t)|/theta0", strain=3.0,
                 segments=N, steps=round(end/dt))
        return r
