"""Trade-study scene: the buckling onset on the compression axis of planar
extension, against the linear analysis of the discrete chain
(tutorials/snakeOrbit/stability.py: written from docs/model.md, calls
nothing of the code; both hydrodynamic models, each with its own drag).

Set-up (tutorials/snakeOrbit's compression runs): one flexible fiber rp
40 (d 0.01 m, L 0.4 m), E 1e9 Pa, eta 1000 Pa s, straight along the
compression axis y of the analytic planar extension u = edot (x, -y, 0),
centred on the stagnation point, bent into the analysis' own fastest
bending mode (the eigenvector of G = G_flow + G_bend with the largest
eigenvalue sigma: a C-shaped bow; its largest hinge angle 1e-7 rad at
one end of the run (less where the mode grows faster) and at most 1.1e-4
rad: linear to 1e-8 of the rate). The
mode keeps its shape: the largest hinge angle goes as exp(sigma t), and a
run measures sigma as the least-squares slope of ln(theta_max) over
edot t >= 1 (the other modes, 10 edot and more faster, have decayed) to
|sigma| t = 7 (at most edot t = 10: the rigid rotation away from the
axis grows as exp(2 edot t) from the round-off).

Error: |sigma_run/sigma - 1|, sigma the analysis' continuous eigenvalue
(of the chain with the run's segments and model), except for the knob
`segments`, whose error is against the converged chain (N -> infinity,
Richardson from N = 64 and 128: what the segments buy) and for `onset`, the relative error of the onset.

Expected error (the analysis stepped with each scheme, docs/model.md
"Time integration"; on the mode, theta_{n+1} = z theta_n, a run at dt
measures ln(z)/dt):
- explicit Euler: ln(1 + h sigma)/h, relative error -h sigma/2 + O(h^2);
- explicit AB2: the principal root of z^2 = z + h sigma (3z - 1)/2,
  z = 1 + a + a^2/2 - a^3/4 + O(a^4) (a = h sigma), relative error
  -(5/12)(h sigma)^2 + O(h^3): second order;
- implicit bending (Euler, and AB2 = IMEX): the bending part is backward
  Euler: first order. For one mode with flow rate f and bending rate b
  (sigma = f + b, b < 0): Euler z = 1 + h sigma/(1 - h b), relative error
  h (b - sigma/2) + O(h^2); IMEX, whose AB2 extrapolation puts the flow
  rate at the step's middle, r_x = f theta_n (1 + h sigma/2 + O(h^2)),
  z = 1 + h sigma + h^2 sigma (f/2 + b), relative error h b/2 + O(h^2).
  (beadChain, 16 segments, 2 x onset: the IMEX rows' -1.02 h edot give
  b = -2.04 edot, which predicts Euler's -3.05 h edot; measured -3.0.)
Each row's message gives this predicted error (the analysis stepped with
the run's scheme, dt, first Euler step, seed and fit window); the run
must reproduce it: what is left, |sigma_run - sigma_scheme|/|sigma|, is the
nonlinearity and the round-off (1e-8 here).

Knobs: deltaT (edot dt, AB2 and Euler with implicit bending, beadChain, 16
segments, 2 x onset); bending explicit/implicit x AB2/Euler (beadChain, 4
segments, 2 x onset; and 16 segments explicit at edot dt 2e-4 and 1e-4,
about the guard's explicit limit 1.37e-4, where AB2's error is 1e-8);
segments (slenderBody, 2 to 32, at 2 x the onset of 16 segments, edot dt
1e-4, against the converged chain); hydrodynamics
(both models at the same eta edot, 2 x slenderBody's onset, each against
its own analysis); etaEdot (the bending parameter eta edot/onset, 0.5 to
2, beadChain); onset (each model, and beadChain at edot dt 0.016: the
zero of the rate interpolated between 0.98 and 1.02 x the analysis'
onset, the same interpolation applied to the analysis' rates; the
schemes' onset is exact, theta_{n+1} = theta_n where G theta = 0, so the
error left is that of the interpolation of the scheme's rate, O(h 0.02^2)).
CPU per unit strain: per unit edot t, of one fiber (a run's CPU over
its identical copies)."""
import math
import os
import sys

import numpy as np

import foamCase as fc

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "tutorials", "snakeOrbit"))
import stability  # noqa: E402

RP, D, ETA, E = 40.0, 0.01, 1000.0, 1e9
# the converged chain: sigma(N) converges as N^-2 (N 16, 32, 64, 128, 256 at
# 2 x slenderBody's onset: 1.71831, 1.70981, 1.70769, 1.70716, 1.70703 edot),
# so sigma(inf) = sigma(128) + (sigma(128) - sigma(64))/3 (1.70698; from 128
# and 256 the same to 1e-7)
N_RICHARDSON = (64, 128)
FIT_T0 = 1.0            # edot t where the fit starts
GROWTH = 7.0            # |sigma| t_end
MAX_EDOT_T = 10.0
RECORDS = 200           # records per run (orientationInterval)


def copies(N):
    """Identical fibers per run, 0.05 m apart in z (the flow has no z), so
    that a run's CPU time is well above the clock's resolution: 128
    segments at least; the CPU is reported per fiber"""
    return max(8, 128//N)
INTEGRATORS = {"AB2": "adamsBashforth2", "Euler": "euler"}

_cache = {}


def analysis(model, N, etaEdot):
    """(Gf, Gb, sigma, mode) of the chain's mirror-symmetric bending modes
    at eta edot: the rate matrices in an orthonormal basis Q of the
    symmetric hinge-angle vectors (theta_j = theta_{N-j}), the largest
    eigenvalue and its mode (hinge angles, max |v| = 1), and Q.

    Why the symmetric subspace: stability.py's G takes the rates of unit
    hinge angles with the first segment held on the axis, so each column
    carries a rigid rotation, which drives antisymmetric hinge rates (the
    bead or segment rotational drag): G is 0.3 to 0.7 % off mirror
    symmetry in that block only (block-triangular in the symmetric /
    antisymmetric basis). The C-mode's eigenvalue is the same (to 1e-11),
    its eigenvector is not: seeded with G's own, the fiber starts rotated
    by 5e-3 of its bow and that rotation away from the axis grows as
    exp(2 edot t)."""
    key = (model, N, etaEdot)
    if key not in _cache:
        Gf, Gb, _ = stability.rateMatrices(model, N, RP, D, ETA, E, etaEdot/ETA)
        n = N - 1
        U, S, _ = np.linalg.svd(0.5*(np.eye(n) + np.eye(n)[::-1]))
        Q = U[:, S > 0.5]
        Gf, Gb = Q.T @ Gf @ Q, Q.T @ Gb @ Q
        ev, vec = np.linalg.eig(Gf + Gb)
        k = int(np.argmax(ev.real))
        if abs(ev[k].imag) > 1e-12*abs(ev[k].real):
            raise RuntimeError(f"buckling: complex leading rate {ev[k]} ({model}, N {N})")
        v = Q @ np.real(vec[:, k])
        _cache[key] = (Gf, Gb, float(ev[k].real), v/v[np.argmax(np.abs(v))], Q)
    return _cache[key]


def onset(model, N):
    key = ("onset", model, N)
    if key not in _cache:
        _cache[key] = stability.onset(model, N, RP, D, ETA, E)
    return _cache[key]


def chain(N, theta):
    """Hinge positions of a chain along y with hinge angles theta (N - 1),
    in the x-y plane, its directions antisymmetric about the middle (the
    chord exactly along y), centred (segment centres) at the origin"""
    l = RP*D/N
    phi = np.concatenate(([0.0], np.cumsum(-np.asarray(theta))))
    phi -= 0.5*(phi[0] + phi[-1])
    x = [np.zeros(3)]
    for p in phi:
        x.append(x[-1] + l*np.array([math.sin(p), math.cos(p), 0.0]))
    x = np.array(x)
    return x - 0.5*(x[:-1] + x[1:]).mean(axis=0)


def stepScheme(Gf, Gb, Q, th0, dt, steps, every, integrator, implicit):
    """The linear chain stepped as fiberFoam steps it (docs/model.md, the
    table of "Time integration"; the first step Euler), in the basis Q:
    the largest hinge angle every `every` steps"""
    G = Gf + Gb
    Minv = np.linalg.inv(np.eye(len(G)) - dt*Gb) if implicit else None
    th, prev = Q.T @ np.asarray(th0, float), None
    out = [np.abs(Q @ th).max()]
    for k in range(steps):
        if implicit and integrator == "AB2":
            rf = Gf @ th
            rx = rf if prev is None else 1.5*rf - 0.5*prev
            prev = rf
            r = rx + Minv @ (Gb @ (th + dt*rx))
        elif implicit:
            r = Minv @ (G @ th)
        else:
            rn = G @ th
            r = rn if prev is None or integrator == "Euler" else 1.5*rn - 0.5*prev
            prev = rn
        th = th + dt*r
        if (k + 1) % every == 0:
            out.append(np.abs(Q @ th).max())
    return np.array(out)


def fitRate(t, theta, edot):
    m = (t*edot >= FIT_T0 - 1e-9) & (theta > 0)
    if m.sum() < 10:
        return math.nan
    return float(np.polyfit(t[m], np.log(theta[m]), 1)[0])


class Buckling:
    name = "buckling"

    def knobs(self, quick):
        out = []
        hs = (0.008, 0.004, 0.002) if quick else (0.016, 0.008, 0.004, 0.002, 0.001)
        for tag in (("AB2",) if quick else ("AB2", "Euler")):
            for h in hs:
                out.append(("deltaT", f"{tag}-implicit {h:g}",
                            dict(model="beadChain", N=16, factor=2.0, h=h, integrator=tag,
                                 implicit=True)))
        hb = (0.02, 0.01, 0.005) if quick else (0.02, 0.01, 0.005, 0.0025)
        for tag in (("AB2",) if quick else ("AB2", "Euler")):
            for impl in (False, True):
                for h in hb:
                    out.append(("bending", f"{tag}-{'implicit' if impl else 'explicit'} {h:g}",
                                dict(model="beadChain", N=4, factor=2.0, h=h, integrator=tag,
                                     implicit=impl)))
        if not quick:
            for h in (2e-4, 1e-4):      # 16 segments explicit: the guard's limit
                out.append(("bending", f"AB2-explicit 16 segments {h:g}",
                            dict(model="beadChain", N=16, factor=2.0, h=h, integrator="AB2",
                                 implicit=False)))
        same = 2*onset("slenderBody", 16)
        # at edot dt 1e-4 the time step's error (-8.6e-5) is a twentieth of
        # that of 32 segments
        for n in ((4, 8, 16) if quick else (2, 4, 8, 16, 32)):
            out.append(("segments", str(n),
                        dict(model="slenderBody", N=n, etaEdot=same, h=1e-4,
                             integrator="AB2", implicit=True, converged=True)))
        for m in ("beadChain", "slenderBody"):
            out.append(("hydrodynamics", f"{m}, eta edot {same:.4g} Pa",
                        dict(model=m, N=16, etaEdot=same, h=0.002, integrator="AB2",
                             implicit=True)))
        for f in ((0.5, 1.1, 2) if quick else (0.5, 0.9, 1.1, 1.5, 2)):
            out.append(("etaEdot", f"{f:g} x onset",
                        dict(model="beadChain", N=16, factor=f, h=0.002, integrator="AB2",
                             implicit=True)))
        # every scheme's fixed point is the flow's steady state, so the
        # onset does not depend on the step (the rate near it does)
        for m, h in (("beadChain", 0.002), ("slenderBody", 0.002)) + \
                (() if quick else (("beadChain", 0.016),)):
            out.append(("onset", f"{m} edot dt {h:g}",
                        dict(model=m, N=16, h=h, integrator="AB2", implicit=True, onset=True)))
        return out

    def measure(self, work, model, N, etaEdot, h, integrator, implicit):
        """One run: the measured rate, the analysis' sigma and the scheme's
        prediction; the run's dict (ok, cpu, message, ...)"""
        Gf, Gb, sigma, v, Q = analysis(model, N, etaEdot)
        edot = etaEdot/ETA
        edotT = min(max(GROWTH*edot/abs(sigma), 2*FIT_T0 + 1.0), MAX_EDOT_T)
        dt = h/edot
        steps = int(round(edotT/h))
        every = max(1, steps//RECORDS)
        steps = every*(steps//every)
        end = steps*dt
        nCopies = copies(N)
        # largest hinge angle from 1e-7 to 1.1e-4 rad (growing), or back; a
        # mode that grows by more than exp(7) in the shortest run (edot t =
        # 3) starts smaller (at 5.6e-3 rad the O(theta^2) terms showed, 1.5e-5)
        g = sigma*end
        theta0 = 1e-7*math.exp(max(-g, 0.0) + min(GROWTH - g, 0.0))

        def write(case):
            fc.boxMesh(case, (-0.5, -0.5, -0.05), (0.5, 0.5, 0.05*nCopies), (1, 1, 1))
            fc.seedDict(case, D)
            c = chain(N, theta0*v)
            fc.fibersCsv(case, [c + [0, 0, 0.05*k] for k in range(nCopies)])
            fc.properties(case, {
                "material": {"rho": ETA, "E": E, "sigmaU": 1e30},
                "hydrodynamics": {"model": model},
                "flowProvider": {"model": "analytic",
                                 "analyticCoeffs": {"flow": "planarExtension",
                                                    "rate": float(edot), "nu": 1.0}},
                "integrator": {"model": INTEGRATORS[integrator]},
                "bending": {"model": "linearHinge",
                            "linearHingeCoeffs": {"implicit": implicit}},
                "logInterval": 10000000,
                "orientationInterval": every})
        r = fc.Run(work, dt, end, write).run()
        r.update(strain=end*edot, segments=N, steps=steps, sigma=sigma, cpu=r["cpu"]/nCopies)
        if r["ok"]:
            # the copy farthest from the analysis (they are identical to round-off)
            rates = [fitRate(t, th, edot) for t, _, th in fc.readOrientations(work).values()]
            r["rate"] = max(rates, key=lambda x: abs(x - sigma) if np.isfinite(x) else np.inf)
            pred = stepScheme(Gf, Gb, Q, theta0*v, dt, steps, every, integrator, implicit)
            r["scheme"] = fitRate(every*dt*np.arange(len(pred)), pred, edot)
            if len(rates) != nCopies or not np.isfinite(r["rate"]):
                r.update(ok=False, message=f"{len(rates)} fibers: no rate fitted")
        return r

    def run(self, work, s):
        model, N = s["model"], s["N"]
        if s.get("onset"):
            return self.runOnset(work, s)
        etaEdot = s.get("etaEdot") or s["factor"]*onset(model, N)
        r = self.measure(work, model, N, etaEdot, s["h"], s["integrator"], s["implicit"])
        r["measure"] = "|sigma_run/sigma - 1|"
        if not r["ok"]:
            return r
        sigma, edot = r["sigma"], etaEdot/ETA
        if s.get("converged"):
            s1, s2 = (analysis(model, n, etaEdot)[2] for n in N_RICHARDSON)
            ref = s2 + (s2 - s1)/3
            r["measure"] = "|sigma_run/sigma(N -> inf) - 1|"
            r["error"] = abs(r["rate"]/ref - 1)
            r["message"] = (f"sigma_run/edot {r['rate']/edot:.6g}; the chain of {N} segments "
                            f"{sigma/edot:.6g}, converged {ref/edot:.6g}; run against "
                            f"its own chain {abs(r['rate']/sigma - 1):.3g}, the scheme's "
                            f"prediction {abs(r['scheme']/sigma - 1):.3g}")
        else:
            r["error"] = abs(r["rate"]/sigma - 1)
            r["message"] = (f"eta edot {etaEdot:.5g} Pa ({etaEdot/onset(model, N):.4g} x onset "
                            f"{onset(model, N):.5g} Pa); sigma/edot {sigma/edot:.6g}, run "
                            f"{r['rate']/edot:.6g}; the scheme predicts "
                            f"{r['scheme']/sigma - 1:+.3g}, the run {r['rate']/sigma - 1:+.3g} "
                            f"(difference {abs(r['rate'] - r['scheme'])/abs(sigma):.2g})")
        r["predicted"] = abs(r["scheme"]/sigma - 1)
        return r

    def runOnset(self, work, s):
        """The onset: the zero of the rate, linear in eta edot between 0.98
        and 1.02 x the analysis' onset, of the runs and of the analysis'
        own rates at the same two points (so that the interpolation's own
        error, O(0.02^2), is not counted)"""
        model, N = s["model"], s["N"]
        e0 = onset(model, N)
        runs, cpu, steps = [], 0.0, 0
        for k, f in enumerate((0.98, 1.02)):
            r = self.measure(f"{work}/{k}", model, N, f*e0, s["h"], s["integrator"],
                             s["implicit"])
            if not r["ok"]:
                r["measure"] = "|onset_run/onset - 1|"
                return r
            runs.append((f*e0, r))
            cpu += r["cpu"]
            steps += r["steps"]

        def zero(vals):
            (e1, s1), (e2, s2) = vals
            return e1 - s1*(e2 - e1)/(s2 - s1)
        eRun = zero([(e, r["rate"]) for e, r in runs])
        eSch = zero([(e, r["scheme"]) for e, r in runs])
        eAna = zero([(e, r["sigma"]) for e, r in runs])
        return {"ok": True, "cpu": cpu, "steps": steps, "segments": N,
                "strain": sum(r["strain"] for _, r in runs),
                "error": abs(eRun/eAna - 1), "predicted": abs(eSch/eAna - 1),
                "measure": "|onset_run/onset - 1|",
                "message": (f"onset eta edot: run {eRun:.6g} Pa, analysis {e0:.6g} Pa "
                            f"(interpolated {eAna:.6g}), the scheme predicts {eSch:.6g} Pa "
                            f"at edot dt {s['h']:g}")}
