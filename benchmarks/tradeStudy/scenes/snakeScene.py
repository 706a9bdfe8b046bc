"""Trade-study scene: the snake orbit of tutorials/snakeOrbit (one flexible
fiber rp 40, d 0.01 m, 16 segments, E 1e9 Pa, beadChain, AB2 with implicit
bending, in simple shear at 5 times Forgacs-Mason's (eta gdot)_crit,
1000 Pa s; along the flow with a 1e-4 rad half-sine bow, to strain 100:
one flip, in which the fiber buckles into an S and straightens again).

What the scene is for: adaptive time stepping against the best fixed step
at equal error (issue 12, section 5). The step matters during the flip
only (the bending and the rotation are fast there), which is what the
adaptive limits (maxRotation, maxHingeAngleChange) follow; maxStrain, the
flow's rate times the step, is the same all along in a uniform shear.

No closed form for the buckled shape: the reference is the same run at
gdot deltaT 3.125e-4 (how converged: the error of 1.25e-3, the finest
value of the table). Error: the max over the records (every 0.5 strain) of
|theta_max(t) - theta_max,ref(t)|/max theta_max,ref, the largest hinge
angle (the snake's shape); the message gives the largest angle between
the end-to-end directions too.

CPU: the median of REPEATS identical runs (the runs take 0.02 to 1 s of
CPU, a single one is off by up to a third on this shared machine; the
message gives the spread)."""
import os
import shutil
import subprocess

import numpy as np

import foamCase as fc

HERE = os.path.dirname(os.path.abspath(__file__))
MAKEFIBER = os.path.join(HERE, "..", "..", "..", "tutorials", "snakeOrbit", "makeFiber.py")
RP, D, N, E, ETA = 40.0, 0.01, 16, 1e9, 1000.0
FM = E*(np.log(2*RP) - 1.75)/(2*RP**4)      # Forgacs-Mason (eta gdot)_crit [Pa]
GDOT = 5*FM/ETA
STRAIN = 100.0
SAMPLE = 0.5
REF_GDOT_DT = 3.125e-4
# the adaptive limits at factor 1 (fiberTimeStepControl's defaults)
LIMITS = {"maxStrain": 0.01, "maxRotation": 0.005, "maxHingeAngleChange": 0.005}
REPEATS = 5


class Snake:
    name = "snake"

    def knobs(self, quick):
        g = [0.02, 0.01, 0.005] if quick else [0.02, 0.01, 0.005, 0.0025, 0.00125]
        out = [("deltaT", f"gdot dt {x:g}", dict(gdotDt=x)) for x in g]
        for f in ((2, 1, 0.5) if quick else (2, 1, 0.5, 0.25)):
            out.append(("adaptive", f"limits x {f:g}",
                        dict(gdotDt=1e-3, limits={k: v*f for k, v in LIMITS.items()})))
        # no maxStrain: the step from the turn and the hinge angles alone,
        # small while the fiber flips and buckles, large while it is aligned
        for f in ((1, 0.25) if quick else (1, 0.5, 0.25, 0.125)):
            out.append(("adaptive", f"rotation and hinge limits x {f:g}",
                        dict(gdotDt=1e-3, limits={"maxStrain": 1e3,
                                                  "maxRotation": LIMITS["maxRotation"]*f,
                                                  "maxHingeAngleChange":
                                                  LIMITS["maxHingeAngleChange"]*f})))
        # what bending buys (README "Sub-models per tutorial"): free hinges
        out.append(("subModels", "bending none", dict(gdotDt=0.01, bending="none")))
        return out

    def _run(self, work, gdotDt, limits=None, bending="linearHinge"):
        def write(case):
            fc.boxMesh(case, (-0.5, -0.5, -0.05), (0.5, 0.5, 0.05), (1, 1, 1))
            fc.seedDict(case, D)
            os.makedirs(f"{case}/constant", exist_ok=True)
            with open(f"{case}/constant/fibers.csv", "w") as f:
                subprocess.check_call(["/usr/bin/python3", MAKEFIBER, "--rp", str(RP), "--d",
                                       str(D), "--segments", str(N), "--angle", "0",
                                       "--bow", "1e-4"], stdout=f)
            props = {
                "material": {"rho": 1000.0, "E": E, "sigmaU": 1e15},
                "hydrodynamics": {"model": "beadChain"},
                "flowProvider": {"model": "analytic",
                                 "analyticCoeffs": {"flow": "simpleShear",
                                                    "shearRate": float(GDOT), "nu": 1.0}},
                "integrator": {"model": "adamsBashforth2"},
                "bending": {"model": "linearHinge", "linearHingeCoeffs": {"implicit": True}}
                if bending == "linearHinge" else {"model": bending},
                "logInterval": 10000000,
                "orientationInterval": 1 if limits else max(1, round(SAMPLE/gdotDt)),
            }
            if limits:
                props["adjustTimeStepCoeffs"] = {k: float(v) for k, v in limits.items()}
            fc.properties(case, props)
        adaptive = dict(maxDeltaT=0.2/GDOT) if limits else None
        return fc.Run(work, gdotDt/GDOT, STRAIN/GDOT, write, adaptive).run()

    def reference(self, work):
        ref = os.path.join(os.path.dirname(work), "snake-reference")
        if not os.path.isfile(f"{ref}/postProcessing/fiberCloud/0/orientations.dat"):
            r = self._run(ref, REF_GDOT_DT)
            if not r["ok"]:
                raise RuntimeError(f"snake reference stopped: {r['message']}")
        return fc.readOrientations(ref)[0]

    def run(self, work, s):
        tRef, eRef, thRef = self.reference(work)
        args = (s["gdotDt"], s.get("limits"), s.get("bending", "linearHinge"))
        r = self._run(work, *args)
        cpus = [r["cpu"]]
        for _ in range(REPEATS - 1 if r["ok"] else 0):
            rk = self._run(f"{work}.repeat", *args)
            shutil.rmtree(f"{work}.repeat", ignore_errors=True)
            if rk["ok"] and rk.get("nSteps") == r.get("nSteps"):
                cpus.append(rk["cpu"])
        r["cpu"] = float(np.median(cpus))
        if r["ok"]:
            t, e, th = fc.readOrientations(work)[0]
            times = SAMPLE/GDOT*np.arange(1, round(STRAIN/SAMPLE) + 1)
            tha, thb = fc.atTimes(t, th, times), fc.atTimes(tRef, thRef, times)
            ea, eb = fc.atTimes(t, e, times), fc.atTimes(tRef, eRef, times)
            if tha is not None and thb is not None:
                r["error"] = float(np.max(abs(tha - thb))/thRef.max())
                ea = ea/np.linalg.norm(ea, axis=1)[:, None]
                cos = np.clip(np.sum(ea*eb, axis=1), -1, 1)
                r["message"] = (f"end-to-end direction off by up to "
                                f"{np.arccos(cos).max():.3g} rad; largest hinge angle "
                                f"{thRef.max():.3g} rad (reference); CPU the median of "
                                f"{len(cpus)} runs, {min(cpus):.3g} to {max(cpus):.3g} s")
            else:
                r["ok"], r["message"] = False, "record times differ from the reference"
        r.update(measure="max |theta_max - ref|/max theta_max,ref", strain=STRAIN, segments=N,
                 steps=r.get("nSteps") or round(STRAIN/s["gdotDt"]), adaptive="limits" in s)
        return r
