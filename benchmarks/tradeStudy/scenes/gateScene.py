"""Trade-study scene: the gate contraction's sub-models on and off (issue
12, section 3: what turning one off changes in the result and the cost).
The tutorial tutorials/gateContraction for ramie in Moplen 3307 (30
fibers, 12 ms: its default size for one pair), run by its own Allrun with
one sub-model changed in fibers/constant/fiberCloudProperties: the full
model (contacts, Coulomb friction mu 0.3, wall patches, implicit bending,
criticalAngle breakage), friction none, breakage none, and contact none
(with wall none: walls act through the contact law). No closed form: the
"error" is the change of the result against the full model, in cuts per
fiber (the tutorial's summary.csv) and, in the message, the mean length
after the gate. CPU: fiberFoam's own (its log's ExecutionTime, less
nothing: the start-up is under 1 % of the 48,000 steps), per ms of flow
time in the column "per unit strain"."""
import csv
import os
import re
import shutil
import subprocess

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


class Gate:
    name = "gate"

    def knobs(self, quick):
        return [("subModels", v, dict(variant=v)) for v in VARIANTS]

    def run(self, work, s):
        shutil.rmtree(work, ignore_errors=True)
        shutil.copytree(TUTORIAL, work, ignore=shutil.ignore_patterns(
            "fibers-*", "flow-*", "*.png", "log.*"))
        setModels(f"{work}/fibers/constant/fiberCloudProperties", VARIANTS[s["variant"]])
        with open(f"{work}/log.Allrun", "w") as log:
            rc = subprocess.call(["./Allrun", "-pairs", PAIR, "-endTime", str(END_MS/1000)],
                                 cwd=work, stdout=log, stderr=subprocess.STDOUT)
        r = {"measure": "change of cuts per fiber against the full model",
             "strain": END_MS, "segments": "", "steps": ""}
        fiberLog = f"{work}/fibers-{PAIR}/log.fiberFoam"
        if rc != 0 or not os.path.isfile(f"{work}/summary.csv"):
            msg = "Allrun failed"
            if os.path.isfile(fiberLog):
                m = re.search(r"FOAM FATAL (?:IO )?ERROR.*?\n\s*\n?(.*?)\n",
                              open(fiberLog).read(), re.S)
                msg = m.group(1).strip()[:300] if m else msg
            r.update(ok=False, message=msg)
            return r
        row = next(csv.DictReader(open(f"{work}/summary.csv")))
        text = open(fiberLog).read()
        cpu = float(re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", text)[-1])
        segs = re.findall(r"segments (\d+)", text)
        steps = round(END_MS/1000/2.5e-7)
        cuts = float(row["cutsPerFiber"])
        if s["variant"] == "full model":
            self.full = (cuts, float(row["meanL_after_mm"]))
        full = getattr(self, "full", (cuts, float(row["meanL_after_mm"])))
        r.update(ok=True, cpu=cpu, error=abs(cuts - full[0]),
                 segments=int(segs[-1]) if segs else "", steps=steps,
                 message=f"cuts per fiber {cuts:g} (full {full[0]:g}), mean length after "
                         f"the gate {row['meanL_after_mm']} mm (full {full[1]:g})")
        return r
