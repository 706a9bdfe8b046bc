"""Trade-study scenes in analytic simple shear u = (gdot y, 0, 0), gdot = 1
1/s, eta = 1000 Pa s, rigid fibers (E/(eta gdot) = 1e9 unless a knob sets
E), no contacts, no walls: every error is against a closed form.

jeffery   rp 20 (d 0.01 m, L 0.2 m), two initial directions (x, and
          (1, 0.3, 1) out of the shear plane), 8 copies of each at y = 0
          (no drift), to strain 90 (one period: 89.4 beadChain, 90.5
          slenderBody). Error: the largest angle between a fiber's
          end-to-end vector and the exact Jeffery direction p(t) =
          exp(B t) p0/|exp(B t) p0| of the model's own effective aspect
          ratio (beadChain: re = sqrt((N_b^2 + 1)/2); slenderBody: Cox),
          over the writes every 0.5 strain. Knobs: deltaT (AB2, Euler),
          segments per fiber, hydrodynamics (also against Cox's re, the
          physical cylinder), bending (explicit/implicit at E 1e9, 8
          segments, to strain 20).
ensemble  200 rods rp 10 (2 segments), isotropic random directions (seed
          1), to strain 30. Error: max over the writes of ||A - A_exact||_F,
          A = <e e> of the fibers, A_exact the average of the exact Jeffery
          directions of the same initial directions (no closure). Knobs:
          deltaT (AB2, Euler), hydrodynamics."""
import math

import numpy as np

import foamCase as fc

GDOT = 1.0
# accuracy presets: the strain per step each one stands for (fiberCloud.C)
PRESETS = {"fast": 0.05, "balanced": 0.01, "accurate": 0.0025}
GRADU = [[0, GDOT, 0], [0, 0, 0], [0, 0, 0]]
D = 0.01


def flowProps(model="beadChain", integrator="adamsBashforth2", implicit=True, E=1e12,
              orientationInterval=50):
    return {
        "material": {"rho": 1000.0, "E": float(E), "sigmaU": 1e15},
        "hydrodynamics": {"model": model},
        "flowProvider": {"model": "analytic",
                         "analyticCoeffs": {"flow": "simpleShear", "shearRate": GDOT,
                                            "nu": 1.0}},
        "integrator": {"model": integrator},
        "bending": {"model": "linearHinge", "linearHingeCoeffs": {"implicit": implicit}},
        "logInterval": 100000,
        "orientationInterval": orientationInterval,
    }


def effectiveRe(model, rp, nBeads):
    return fc.beadChainRe(nBeads) if model == "beadChain" else fc.coxRe(rp)


def maxAngleError(case, p0s, lam):
    """Largest angle [rad] between e(t) and the exact Jeffery p(t)"""
    worst = 0.0
    for fid, (t, e, _) in fc.readOrientations(case).items():
        ex = fc.jefferyExact(p0s[fid], GRADU, lam, t)
        c = np.clip(np.abs(np.sum(e*ex, axis=1)), 0, 1)   # e and -e are one direction
        worst = max(worst, float(np.max(np.arccos(c))))
    return worst


class Jeffery:
    name = "jeffery"
    strain = 90.0
    rp = 20

    def knobs(self, quick):
        dts = [0.25, 0.1, 0.05, 0.025, 0.01] if quick else [0.25, 0.1, 0.05, 0.025, 0.01, 0.005]
        out = []
        for integ, tag in (("adamsBashforth2", "AB2"), ("euler", "Euler")):
            for dt in dts:
                out.append(("deltaT", f"{tag} {dt:g}", dict(dt=dt, integrator=integ)))
        for n in (1, 2, 4, 5, 10, 20):
            out.append(("segments", str(n), dict(nSeg=n)))
        for preset, strain in PRESETS.items():
            out.append(("accuracy", preset, dict(accuracy=preset, dt=strain)))
        for m in ("beadChain", "slenderBody"):
            out.append(("hydrodynamics", f"{m}, own law", dict(model=m)))
            out.append(("hydrodynamics", f"{m}, vs Cox re", dict(model=m, reference="cox")))
        # E 1e9: eta gdot at 0.17 of Forgacs-Mason's buckling value, explicit
        # limit 2.9e-4 s (the guard's); to strain 20
        for implicit, dt in ((True, 0.01), (True, 1e-3), (False, 5e-4), (False, 2.5e-4),
                             (False, 1e-4)):
            out.append(("bending", f"{'implicit' if implicit else 'explicit'} {dt:g}",
                        dict(E=1e9, implicit=implicit, dt=dt, nSeg=8, strain=20.0)))
        return out

    def run(self, work, s):
        dt, nSeg = s.get("dt", 0.01), s.get("nSeg", 4)
        model, strain = s.get("model", "beadChain"), s.get("strain", self.strain)
        L = self.rp*D
        dirs = [np.array([1.0, 0, 0]), np.array([1.0, 0.3, 1.0])/math.sqrt(2.09)]
        chains, p0s = [], []
        for k in range(16):
            centre = (-1.05 + 0.3*(k % 8), 0.0, -0.15 + 0.3*(k//8))
            p0 = dirs[k//8]
            chains.append(fc.straightChain(centre, p0, L, nSeg))
            p0s.append(p0)
        interval = max(1, round(0.5/dt))

        def write(case):
            fc.boxMesh(case, (-1.3, -0.3, -0.4), (1.3, 0.3, 0.4), (13, 3, 4))
            fc.seedDict(case, D)
            fc.fibersCsv(case, chains)
            props = flowProps(model, s.get("integrator", "adamsBashforth2"),
                              s.get("implicit", True), s.get("E", 1e12), interval)
            if "accuracy" in s:     # the preset's own defaults
                props["accuracy"] = s["accuracy"]
                del props["integrator"]
                props["bending"] = {"model": "linearHinge"}
            fc.properties(case, props)
        r = fc.Run(work, dt, strain, write).run()
        if r["ok"]:
            re = fc.coxRe(self.rp) if s.get("reference") == "cox" else \
                effectiveRe(model, self.rp, self.rp)
            r["error"] = maxAngleError(work, p0s, fc.shapeFactor(re))
        r.update(measure="max angle to exact Jeffery [rad]", strain=strain,
                 segments=16*nSeg, steps=round(strain/dt))
        return r


class Ensemble:
    name = "ensemble"
    strain = 30.0
    rp = 10

    def knobs(self, quick):
        dts = [0.1, 0.05, 0.02] if quick else [0.1, 0.05, 0.02, 0.01]
        out = []
        for integ, tag in (("adamsBashforth2", "AB2"), ("euler", "Euler")):
            for dt in dts:
                out.append(("deltaT", f"{tag} {dt:g}", dict(dt=dt, integrator=integ)))
        for m in ("beadChain", "slenderBody"):
            out.append(("hydrodynamics", m, dict(model=m)))
        return out

    def run(self, work, s):
        dt, model = s.get("dt", 0.02), s.get("model", "beadChain")
        rng = np.random.default_rng(1)
        L, nSeg = self.rp*D, 2
        chains, p0s = [], []
        for k in range(200):
            p = rng.normal(size=3)
            p /= np.linalg.norm(p)
            centre = (-1.05 + 0.15*(k % 15), 0.0, -1.0 + 0.15*(k//15))
            chains.append(fc.straightChain(centre, p, L, nSeg))
            p0s.append(p)
        interval = max(1, round(0.5/dt))

        def write(case):
            fc.boxMesh(case, (-1.2, -0.2, -1.1), (1.2, 0.2, 1.1), (8, 2, 8))
            fc.seedDict(case, D)
            fc.fibersCsv(case, chains)
            fc.properties(case, flowProps(model, s.get("integrator", "adamsBashforth2"),
                                          True, 1e12, interval))
        r = fc.Run(work, dt, self.strain, write).run()
        if r["ok"]:
            lam = fc.shapeFactor(effectiveRe(model, self.rp, self.rp))
            rec = fc.readOrientations(work)
            t = rec[0][0]
            A = np.zeros((len(t), 3, 3))
            Ax = np.zeros_like(A)
            for fid, (tf, e, _) in rec.items():
                A += np.einsum("ti,tj->tij", e, e)
                ex = fc.jefferyExact(p0s[fid], GRADU, lam, tf)
                Ax += np.einsum("ti,tj->tij", ex, ex)
            n = len(rec)
            r["error"] = float(np.max(np.linalg.norm((A - Ax)/n, axis=(1, 2))))
        r.update(measure="max ||A - A_Jeffery||_F", strain=self.strain, segments=400,
                 steps=round(self.strain/dt))
        return r
