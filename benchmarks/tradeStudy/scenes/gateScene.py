"""Trade-study scene: the gate contraction (tutorials/gateContraction,
ramie in Moplen 3307, 30 fibers, 12 ms: its default size for one pair).
The tutorial's Allrun runs once (the flow, the full model at its deltaT
2.5e-7 s, fiberFitCI, the plots); every other value is a copy of that
fiber case next to the same flow (the same seeded fibers), with its
fiberCloudProperties or controlDict changed, run by fiberFoam and
summarised by the tutorial's plotGate.py:

- subModels (issue 12, section 3: what turning one off changes in the
  result and the cost): friction none, breakage none, and contact none
  (with wall none: walls act through the contact law), against the full
  model;
- deltaT: 1.25e-7 s (the reference: half the tutorial's step, every other
  knob at its finest; the flow is the tutorial's mesh, cellPoint), 2.5e-7
  s (the tutorial's), 3e-7, 4e-7, 5e-7, 1e-6 s;
- accuracy: the presets, with fiberFoam's adjustTimeStep (the preset's
  maxStrain, the contact limits, half the guard's explicit limits) from
  deltaT 2.5e-7 s; their saving against the fixed deltaT at equal error.

No closed form: the "error" is the change of the cuts per fiber (the
tutorial's summary.csv) against the full model (subModels) or against the
1.25e-7 s reference (deltaT, accuracy; how converged the tutorial's step
is: its row); the message gives the mean length past the gate, the
largest difference of the cumulative length distributions (by number)
past the gate, and, where the cuts are as many, how far the cuts' times
and places (in the order of time) are from the reference's. Cuts are
counts (20 in 30 fibers): the error moves in steps of 1/30. CPU: fiberFoam's own (its log's ExecutionTime; the start-up is
under 1 % of the 48,000 steps), per ms of flow time in the column "per unit
strain"."""
import csv
import os
import re
import shutil
import subprocess

import foamCase as fc

TUTORIAL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                        "tutorials", "gateContraction")
PAIR = "ramie-moplen3307"
END_MS = 12.0

VARIANTS = {
    "full model": {},
    "friction none": {"friction": "friction        { model none; }"},
    "breakage none": {"breakage": "breakage        { model none; }"},
    "contact and wall none": {"contact": "contact         { model none; }",
                              "friction": "friction        { model none; }",
                              "wall": "wall            { model none; }"},
}
DT = 2.5e-7             # the tutorial's deltaT for ramie [s]
REF_DT = 1.25e-7        # the reference: half the tutorial's step (twice its CPU)
PRESETS = ("fast", "balanced", "accurate")


def setModels(props, changes):
    text = open(props).read()
    for key, line in changes.items():
        # a one-line entry "key { ... }", else a block "key\n{\n...\n}"
        new, n = re.subn(rf"(?m)^{key}\s+\{{[^\n]*\}}[^\n]*$", line, text, 1)
        if n != 1:
            new, n = re.subn(rf"(?ms)^{key}\s*\n\{{.*?^\}}", line, text, 1)
        if n != 1:
            raise RuntimeError(f"gate scene: no {key} entry in {props}")
        text = new
    open(props, "w").write(text)


def summary(case, log, dt=DT):
    """cuts per fiber, mean length past the gate [mm], fiberFoam CPU [s],
    segments of the last log line, steps (adaptive: the deltaT lines), the
    case"""
    if subprocess.call(["/usr/bin/python3", os.path.join(TUTORIAL, "plotGate.py"), "."],
                       cwd=case, stdout=open(f"{case}/log.plotGate", "w"),
                       stderr=subprocess.STDOUT) != 0:
        raise RuntimeError(f"{case}: plotGate.py failed (log.plotGate)")
    row = next(csv.DictReader(open(f"{case}/summary.csv")))
    text = open(log).read()
    cpu = float(re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", text)[-1])
    segs = re.findall(r"segments (\d+)", text)
    nAdapt = len(re.findall(r"^deltaT = ", text, re.M))
    return (float(row["cutsPerFiber"]), float(row["meanL_after_mm"]), cpu,
            int(segs[-1]) if segs else "", nAdapt + 1 if nAdapt else round(END_MS/1000/dt), case)


def compare(case, ref):
    """How far a run's fibers past the gate and its cuts are from the
    reference's: (largest difference of the cumulative length
    distributions by number past the gate, largest difference of the cut
    times [s] and places [m] in the order of time, None where the counts
    differ)"""
    def lengths(c):
        rows = csv.DictReader(open(f"{c}/lengthDistributions.csv"))
        return sorted(float(r["L_m"]) for r in rows if r["where"] == "afterGate")

    def cuts(c):
        return sorted((float(r["time"]), float(r["x"]), float(r["y"]))
                      for r in csv.DictReader(open(f"{c}/breakage.csv")))
    a, b = lengths(case), lengths(ref)
    ks = 0.0
    for x in a + b:     # the empirical distributions are steps: their largest gap is at a sample
        fa = sum(v <= x for v in a)/max(len(a), 1)
        fb = sum(v <= x for v in b)/max(len(b), 1)
        ks = max(ks, abs(fa - fb))
    ca, cb = cuts(case), cuts(ref)
    if len(ca) != len(cb) or not ca:
        return ks, None, None
    return (ks, max(abs(p[0] - q[0]) for p, q in zip(ca, cb)),
            max(((p[1] - q[1])**2 + (p[2] - q[2])**2)**0.5 for p, q in zip(ca, cb)))


def finished(log):
    return os.path.isfile(log) and re.search(r"(?m)^End\s*$", open(log).read()) is not None


def fatal(log):
    m = re.search(r"FOAM FATAL (?:IO )?ERROR.*?\n\s*\n?(.*?)\n", open(log).read(), re.S)
    return m.group(1).strip()[:300] if m else "fiberFoam failed"


class Gate:
    name = "gate"

    def knobs(self, quick):
        out = [("subModels", v, dict(variant=v)) for v in VARIANTS]
        out += [("deltaT", f"{dt:g}", dict(dt=dt)) for dt in
                ((5e-7,) if quick else (REF_DT, DT, 3e-7, 4e-7, 5e-7, 1e-6))]
        out += [("accuracy", p, dict(accuracy=p)) for p in PRESETS]
        return out

    def base(self, root):
        """The tutorial's Allrun, once: the flow and the full model"""
        base = os.path.join(root, "gate-base")
        if finished(f"{base}/fibers-{PAIR}/log.fiberFoam"):
            return base
        shutil.rmtree(base, ignore_errors=True)
        shutil.copytree(TUTORIAL, base, ignore=shutil.ignore_patterns(
            "fibers-*", "flow-*", "*.png", "log.*"))
        with open(f"{base}/log.Allrun", "w") as log:
            subprocess.call(["./Allrun", "-pairs", PAIR, "-endTime", str(END_MS/1000)],
                            cwd=base, stdout=log, stderr=subprocess.STDOUT)
        # the rendering at its end (pvpython under xvfb-run) is not needed
        # here and fails where no OpenGL is available
        if not finished(f"{base}/fibers-{PAIR}/log.fiberFoam"):
            raise RuntimeError("gate: the tutorial's Allrun failed "
                               f"({base}/log.Allrun, {fatal(f'{base}/fibers-{PAIR}/log.fiberFoam')})")
        return base

    def variant(self, root, name, changes=None, dt=None, accuracy=None):
        """A copy of the base fiber case next to its flow, changed and run;
        (cuts, meanL, cpu, segments, steps), or the guard's message"""
        base = self.base(root)
        src = f"{base}/fibers-{PAIR}"
        if not changes and not accuracy and (dt is None or dt == DT):
            return summary(src, f"{src}/log.fiberFoam")     # the tutorial's own run
        case = os.path.join(base, f"fibers-{name.replace(' ', '_')}")
        if os.path.isfile(f"{case}/summary.csv"):
            return summary(case, f"{case}/log.fiberFoam", dt or DT)
        shutil.rmtree(case, ignore_errors=True)
        for d in ("0", "constant", "system"):
            shutil.copytree(f"{src}/{d}", f"{case}/{d}")
        props = f"{case}/constant/fiberCloudProperties"
        if changes:
            setModels(props, changes)
        cd = f"{case}/system/controlDict"
        text = open(cd).read()
        if dt:
            text = re.sub(r"(?m)^deltaT\s+[^;]+;", f"deltaT {dt!r};", text)
            text = re.sub(r"(?m)^writeInterval\s+[^;]+;",
                          f"writeInterval {max(1, round(END_MS/1000/dt/20))};", text)
        if accuracy:
            open(props, "a").write(f"\naccuracy {accuracy};\n")
            text = re.sub(r"(?m)^writeControl\s+[^;]+;", "writeControl adjustableRunTime;", text)
            text = re.sub(r"(?m)^writeInterval\s+[^;]+;",
                          f"writeInterval {END_MS/1000/20!r};", text)
            text += "\nadjustTimeStep yes;\nmaxDeltaT 1e-5;\n"
        open(cd, "w").write(text)
        rc, _ = fc.cpuRun(["fiberFoam"], case, "log.fiberFoam")
        if rc != 0:
            return fatal(f"{case}/log.fiberFoam")
        return summary(case, f"{case}/log.fiberFoam", dt or DT)

    def run(self, work, s):
        root = os.path.dirname(work)
        r = {"strain": END_MS, "segments": "", "steps": "", "adaptive": "accuracy" in s}
        try:
            if "variant" in s:
                ref = self.variant(root, "full model")
                res = ref if s["variant"] == "full model" else \
                    self.variant(root, s["variant"], VARIANTS[s["variant"]])
                r["measure"] = "change of cuts per fiber against the full model"
                refName = "full model"
            else:
                ref = self.variant(root, f"deltaT {REF_DT:g}", dt=REF_DT)
                if isinstance(ref, str):
                    raise RuntimeError(f"gate reference stopped: {ref}")
                res = self.variant(root, f"deltaT {s['dt']:g}", dt=s["dt"]) if "dt" in s else \
                    self.variant(root, f"accuracy {s['accuracy']}", accuracy=s["accuracy"])
                r["measure"] = f"change of cuts per fiber against deltaT {REF_DT:g} s"
                refName = f"deltaT {REF_DT:g} s"
        except RuntimeError as e:
            r.update(ok=False, message=str(e), measure="")
            return r
        if isinstance(res, str):
            r.update(ok=False, message=res)
            return r
        cuts, meanL, cpu, segs, steps, case = res
        ks, dtCut, dxCut = compare(case, ref[5])
        near = "" if dtCut is None else \
            f"; the cuts' times within {dtCut:.2g} s, places within {dxCut:.2g} m"
        r.update(ok=True, cpu=cpu, error=abs(cuts - ref[0]), segments=segs, steps=steps,
                 message=f"cuts per fiber {cuts:g} ({refName} {ref[0]:g}), mean length after "
                         f"the gate {meanL:g} mm ({refName} {ref[1]:g}); length distributions "
                         f"past the gate differ by up to {ks:.2g}" + near)
        return r
