"""Trade-study scene: a dense shear cell, the 16 % cell of
tutorials/shearCell at half its side (shearCell.py --fraction 0.16 --scale
0.5: 94 nylon fibers rp 15.9, 4 segments, 16.8 % as capsules, packing
grow, cyclic in x and z, sliding walls at y = +-Ly/2), analytic simple
shear gdot 0.5 1/s in 12.2 Pa s, beadChain, AB2, implicit bending,
excludedVolume with the implicit contact treatment, Coulomb friction mu
0.5, wallPlanes; to strain 1 (from the same seeded state every run).

No closed form: the reference is the same scene with every knob the
presets set at its finest (gdot deltaT 6.25e-4; the flow is analytic, so
no interpolation; AB2), and the error is the max over the records (every
0.5 strain) of ||A - A_ref||_F, A = <e e> of the 94 end-to-end
directions. How converged the reference is: the error of gdot deltaT
1.25e-3 (the next-finest value) in the table, and the observed order. The
strain is short on purpose: contacts make the trajectories of a dense
suspension diverge, and over a longer strain the difference of two runs
is the statistical scatter of A (about 1/sqrt(94)), no longer the step's
error (measured: at strain 2, gdot dt 0.01 and 0.005 were 0.018 and 0.017
off, not converging, against 0.011 and 0.0057 at strain 1).

Knobs: deltaT (fixed), accuracy (the presets, with fiberFoam's
adjustTimeStep from gdot deltaT 2e-3: the preset's maxStrain, the contact
limits, half the guard's explicit limit), and contacts off (contact,
friction and wall none: what they change in A, and what they cost)."""
import os
import re
import subprocess

import numpy as np

import foamCase as fc
import contactScene

HERE = os.path.dirname(os.path.abspath(__file__))
SHEARCELL = os.path.join(HERE, "..", "..", "..", "tutorials", "shearCell", "shearCell.py")
GDOT = 0.5
STRAIN = 1.0
SAMPLE = 0.5            # strain between the compared records (gdot dt 0.02: 25 steps)
REF_GDOT_DT = 6.25e-4


class Dense:
    name = "dense"

    def knobs(self, quick):
        g = [0.02, 0.01, 0.005] if quick else [0.02, 0.01, 0.005, 0.0025, 0.00125]
        out = [("deltaT", f"gdot dt {x:g}", dict(gdotDt=x)) for x in g]
        out += [("accuracy", p, dict(accuracy=p, gdotDt=2e-3)) for p in contactScene.PRESETS]
        out += [("subModels", "contact, friction and wall none",
                 dict(gdotDt=0.01, noContacts=True))]
        return out

    def _run(self, work, gdotDt, accuracy=None, noContacts=False):
        dt = gdotDt/GDOT

        def write(case):
            subprocess.check_call(
                ["/usr/bin/python3", SHEARCELL, case, "--fraction", "0.16", "--scale", "0.5",
                 "--strain", str(STRAIN), "--gdotDt", str(gdotDt), "--nSegments", "4",
                 "--orientationStrain", str(SAMPLE)], stdout=subprocess.DEVNULL)
            p = f"{case}/constant/fiberCloudProperties"
            text = open(p).read()
            if accuracy:        # a record every step: the samples land on writes
                text = re.sub(r"(?m)^orientationInterval\s+\d+;", "orientationInterval 1;", text)
                text = re.sub(r"(?m)^integrator\s*\{[^}]*\}", "", text)
                text += f"\naccuracy {accuracy};\n"
            if noContacts:
                for key in ("contact", "friction", "wall"):
                    text = re.sub(rf"(?ms)^{key}\s*\{{[^\n]*\}}[^\n]*$|^{key}\b.*?^\}}",
                                  f"{key} {{ model none; }}", text, count=1)
            open(p, "w").write(text)
        adaptive = dict(maxDeltaT=0.1/GDOT) if accuracy else None
        return fc.Run(work, dt, STRAIN/GDOT, write, adaptive).run()

    def reference(self, work):
        ref = os.path.join(os.path.dirname(work), "dense-reference")
        if not os.path.isfile(f"{ref}/postProcessing/fiberCloud/0/orientations.dat"):
            r = self._run(ref, REF_GDOT_DT)
            if not r["ok"]:
                raise RuntimeError(f"dense reference stopped: {r['message']}")
        return contactScene.orientationTensor(ref)

    def run(self, work, s):
        tRef, Aref = self.reference(work)
        r = self._run(work, s["gdotDt"], s.get("accuracy"), s.get("noContacts", False))
        if r["ok"]:
            t, A = contactScene.orientationTensor(work)
            times = SAMPLE/GDOT*np.arange(1, round(STRAIN/SAMPLE) + 1)
            Aa, Ab = fc.atTimes(t, A, times), fc.atTimes(tRef, Aref, times)
            if Aa is not None and Ab is not None:
                r["error"] = float(np.max(np.linalg.norm(Aa - Ab, axis=(1, 2))))
            else:
                r["ok"], r["message"] = False, "record times differ from the reference"
        r.update(measure="max ||A - A_ref||_F", strain=STRAIN, segments=94*4,
                 steps=r.get("nSteps") or round(STRAIN/s["gdotDt"]),
                 adaptive=bool(s.get("accuracy")))
        return r
