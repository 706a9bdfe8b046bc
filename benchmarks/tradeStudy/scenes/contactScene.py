"""Trade-study scene for the contact knobs: a dilute-to-semi-dilute
suspension in analytic simple shear (gdot 1 1/s, eta 1000 Pa s): 200 rods
rp 10 (d 0.02 m, L 0.2 m, 4 segments, rigid: E 1e12 Pa, implicit bending),
random 3-D, RSA-seeded in the slab |y| < 0.1 m, |x|, |z| < 0.4 m (volume
fraction 9.8 %, phi rp 0.98), excludedVolume contacts (shearRateRef 1, the
flow's eta), AB2, to strain 4. No closed form exists: the reference is the
same scene at the finest settings (deltaT 1.25e-3, Bev 20 with its default
cutoff, the default skin). Error: max over the writes (every 0.25 strain)
of ||A - A_ref||_F, A = <e e> of the 200 fibers, against a reference per
knob: the same scene with that knob at its finest and the others at their
defaults (deltaT 5e-3 s, Bev 10, Aev eta gdot_ref L^2 (the default since a62cf63), the default skin):
deltaT against 1.25e-3 s; the Verlet skin against the default skin (exact
neighbour lists leave the result unchanged: the error must be 0); Aev and
Bev, the stiffness of the law (hard core as either grows), against Aev
16x the default at deltaT 2.5e-3 s and Bev 20 at 1.25e-3 s (Bev 40 at
2.5e-3 s exceeds the guard's overlap bound). How converged each
reference is: its distance from the next-finest value of its knob."""
import os

import numpy as np

import foamCase as fc

D, L = 0.02, 0.2


def seedText():
    return fc.header("dictionary", "system", "fiberSeedDict") + """
cloud fiberCloud;
method box;
boxCoeffs { min (-0.4 -0.1 -0.4); max (0.4 0.1 0.4); }
count 200;
length { distribution fixed; value 0.2; }
diameter { distribution fixed; value 0.02; }
nSegments 4;
orientation { type random3D; }
packing rsa;
seed 1;
"""


def contactProps(dt_interval, Bev=10.0, Aev=None, skin=None, accuracy=None):
    coeffs = {"shearRateRef": 1.0, "Bev": float(Bev)}
    if Aev is not None:
        coeffs["Aev"] = float(Aev)
    if skin is not None:
        coeffs["skin"] = float(skin)
    return {
        "material": {"rho": 1000.0, "E": 1e12, "sigmaU": 1e15},
        "hydrodynamics": {"model": "beadChain"},
        "flowProvider": {"model": "analytic",
                         "analyticCoeffs": {"flow": "simpleShear", "shearRate": 1.0,
                                            "nu": 1.0}},
        "integrator": {"model": "adamsBashforth2"},
        "bending": {"model": "linearHinge", "linearHingeCoeffs": {"implicit": True}},
        "contact": {"model": "excludedVolume", "excludedVolumeCoeffs": coeffs},
        "logInterval": 100000,
        "orientationInterval": dt_interval,
    } if accuracy is None else {
        "accuracy": accuracy,       # the preset's integrator and step
        "material": {"rho": 1000.0, "E": 1e12, "sigmaU": 1e15},
        "hydrodynamics": {"model": "beadChain"},
        "flowProvider": {"model": "analytic",
                         "analyticCoeffs": {"flow": "simpleShear", "shearRate": 1.0,
                                            "nu": 1.0}},
        "bending": {"model": "linearHinge"},
        "contact": {"model": "excludedVolume", "excludedVolumeCoeffs": coeffs},
        "logInterval": 100000,
        "orientationInterval": 1,
    }


def orientationTensor(case):
    rec = fc.readOrientations(case)
    t = rec[min(rec)][0]
    A = np.zeros((len(t), 3, 3))
    for _, (tf, e, _) in rec.items():
        if len(tf) == len(t):
            A += np.einsum("ti,tj->tij", e, e)
    return t, A/len(rec)


PRESETS = ("fast", "balanced", "accurate")
# the segment-scale Aev = eta gdot_ref l^2 [N] (the default before main's
# a62cf63; today's default is eta gdot_ref L^2 = 16 AEV0 here, the Aev
# reference)
AEV0 = 1000.0*1.0*(L/4)**2
REFERENCES = {"deltaT": dict(dt=1.25e-3), "skin": dict(dt=5e-3),
              "Aev": dict(dt=2.5e-3, Aev=16*AEV0), "Bev": dict(dt=1.25e-3, Bev=20.0)}


class Contact:
    name = "contact"
    strain = 4.0

    def knobs(self, quick):
        dts = [0.02, 0.01, 0.005] if quick else [0.02, 0.01, 0.005, 0.0025]
        out = [("deltaT", f"{dt:g}", dict(dt=dt, knob="deltaT")) for dt in dts]
        out += [("skin", f"{s:g} d", dict(skin=s*D, knob="skin")) for s in (0.05, 0.25, 1.0, 4.0)]
        out += [("Aev", f"{f:g} x eta gdot l^2", dict(Aev=f*AEV0, dt=2.5e-3, knob="Aev"))
                for f in (0.25, 1.0, 4.0)]
        out += [("Bev", f"{b:g}", dict(Bev=b, dt=2.5e-3, knob="Bev")) for b in (2.5, 5.0, 10.0)]
        # the presets with fiberFoam's adjustTimeStep (the preset's maxStrain,
        # the contact limits, half the guard's explicit limit), from deltaT
        # 1e-3 s (the guard stops a first step above its explicit limit),
        # against the deltaT reference
        out += [("accuracy", p, dict(accuracy=p, dt=1e-3, knob="deltaT")) for p in PRESETS]
        return out

    def _run(self, work, dt, **kw):
        interval = max(1, round(0.25/dt))

        def write(case):
            fc.boxMesh(case, (-1.5, -0.4, -0.7), (1.5, 0.4, 0.7), (15, 4, 7))
            os.makedirs(f"{case}/system", exist_ok=True)
            with open(f"{case}/system/fiberSeedDict", "w") as f:
                f.write(seedText())
            fc.properties(case, contactProps(interval, **kw))
        adaptive = dict(maxDeltaT=0.1) if kw.get("accuracy") else None
        return fc.Run(work, dt, self.strain, write, adaptive).run()

    def reference(self, work, knob):
        ref = os.path.join(os.path.dirname(work), f"contact-reference-{knob}")
        if not os.path.isfile(f"{ref}/postProcessing/fiberCloud/0/orientations.dat"):
            s = dict(REFERENCES[knob])
            r = self._run(ref, s.pop("dt"), **s)
            if not r["ok"]:
                raise RuntimeError(f"contact reference for {knob} stopped: {r['message']}")
        return orientationTensor(ref)

    def run(self, work, s):
        tRef, Aref = self.reference(work, s["knob"])
        dt = s.get("dt", 0.005)
        kw = {k: s[k] for k in ("Bev", "Aev", "skin", "accuracy") if k in s}
        r = self._run(work, dt, **kw)
        if r["ok"]:
            t, A = orientationTensor(work)
            times = 0.25*np.arange(1, round(self.strain/0.25) + 1)
            Aa, Ab = fc.atTimes(t, A, times), fc.atTimes(tRef, Aref, times)
            if Aa is not None and Ab is not None:
                r["error"] = float(np.max(np.linalg.norm(Aa - Ab, axis=(1, 2))))
            else:
                r["ok"], r["message"] = False, "write times differ from the reference"
        r.update(measure="max ||A - A_ref||_F", strain=self.strain, segments=800,
                 steps=r.get("nSteps") or round(self.strain/dt), adaptive="accuracy" in s)
        return r
