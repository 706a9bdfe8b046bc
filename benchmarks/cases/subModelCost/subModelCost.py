#!/usr/bin/python3
"""What each sub-model costs, on and off (issue 12, section 3), counted in
instructions (valgrind --tool=callgrind), not timed: timings on these
shared machines vary by +-30 %, instruction counts by < 0.1 %.

Scene: 200 rigid rods rp 10 (d 0.02 m, 4 segments, random 3-D, RSA in the
slab |y| < 0.1 m of a 3 x 0.8 x 1.4 m box whose faces are one wall patch),
analytic simple shear 1 1/s, eta 1000 Pa s, beadChain, AB2, 100 steps of
0.01 s. Configurations: every optional sub-model none ("none"); then one
on at a time: bending linearHinge (implicit), contact excludedVolume,
contact + coulomb friction, contact + wall wallPatches (walls act through
the contact law; its ratio to contact alone is printed too), breakage
criticalAngle,
eulerianFields (fiberA fiberVolumeFraction, written once: its work is
at the write, outside evolve, and is printed as the instructions of one
write over those of one step), and all of them. For each: the instructions of Foam::fiberCloud::evolve (inclusive)
per segment-step, and the ratio to "none". For "none" also the
instructions spent inside the none models' functions and in the hinge
bookkeeping that runs whatever the models (FiberSet::hingeAngle for the
particles' hingeAngle field), as a share of evolve: the cost of "none"
over the model removed from the code path.

    subModelCost.py runDir       prints one JSON line per configuration"""
import json
import os
import re
import shutil
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
study = os.path.join(here, "..", "..", "tradeStudy")
sys.path.insert(0, study)
sys.path.insert(0, os.path.join(study, "scenes"))
import foamCase as fc  # noqa: E402
import contactScene as cs  # noqa: E402

STEPS, DT = 100, 0.01
NONE = {"bending": {"model": "none"}, "contact": {"model": "none"},
        "friction": {"model": "none"}, "wall": {"model": "none"},
        "breakage": {"model": "none"}}
CONTACT = {"model": "excludedVolume", "excludedVolumeCoeffs": {"shearRateRef": 1.0}}
ON = {
    "bending": {"bending": {"model": "linearHinge", "linearHingeCoeffs": {"implicit": True}}},
    "contact": {"contact": CONTACT},
    "contactFriction": {"contact": CONTACT,
                        "friction": {"model": "coulomb", "coulombCoeffs": {"mu": 0.5}}},
    "wall": {"contact": CONTACT, "wall": {"model": "wallPatches"}},   # walls act
                                                    # through the contact law
    "breakage": {"breakage": {"model": "criticalAngle"}},
    "eulerianFields": {"eulerianFields": "(fiberA fiberVolumeFraction)"},
}
ON["all"] = {k: v for d in ON.values() for k, v in d.items()}


def case(runDir, name, extra):
    d = os.path.join(runDir, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(f"{d}/system")
    fc.boxMesh(d, (-1.5, -0.4, -0.7), (1.5, 0.4, 0.7), (15, 4, 7))
    with open(f"{d}/system/fiberSeedDict", "w") as f:
        f.write(cs.seedText())
    props = cs.contactProps(0)
    props.update(NONE)
    props.update(extra)
    fc.properties(d, props)
    with open(f"{d}/system/fvSchemes", "w") as f:
        f.write(fc.FV_SCHEMES)
    with open(f"{d}/system/fvSolution", "w") as f:
        f.write(fc.FV_SOLUTION)
    fc.controlDict(d, DT, STEPS*DT)
    for app in ("blockMesh", "fiberSeed"):
        if fc.cpuRun([app], d, f"log.{app}")[0] != 0:
            sys.exit(f"subModelCost: {app} failed in {d}")
    return d


def callgrind(d):
    """{function: inclusive Ir} of fiberFoam under callgrind"""
    out = f"{d}/callgrind.out"
    rc = subprocess.call(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                          "fiberFoam"], cwd=d, stdout=open(f"{d}/log.fiberFoam", "w"),
                         stderr=subprocess.STDOUT)
    if rc != 0:
        sys.exit(f"subModelCost: fiberFoam failed under callgrind in {d}")
    text = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--auto=no",
                           "--threshold=100", out], capture_output=True, text=True).stdout
    ir = {}
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+(\S.*)$", line)
        if m:
            fn = m.group(2).split(" [")[0]
            fn = fn.split(":", 1)[1] if ":" in fn else fn
            ir[fn] = max(ir.get(fn, 0), int(m.group(1).replace(",", "")))
    return ir


def evolveIr(ir):
    return max(v for k, v in ir.items() if k.startswith("Foam::fiberCloud::evolve("))


def main(runDir):
    os.makedirs(runDir, exist_ok=True)
    d = case(runDir, "none", {})
    ir = callgrind(d)
    base = evolveIr(ir)
    segs = 800
    noneModels = sum(v for k, v in ir.items()
                     if re.search(r"::(noContact|noFriction|noWall|noBreakage|noBending)::", k)
                     and "~" not in k)
    hinge = max((v for k, v in ir.items() if k.startswith("fiberCore::FiberSet::hingeAngle(")),
                default=0)
    print(json.dumps({"benchmark": "subModelCost/none",
                      "ir_per_segment_step": base/(segs*STEPS),
                      "none_models_ir_share": noneModels/base,
                      "hinge_bookkeeping_ir_share": hinge/base}), flush=True)
    irs = {}
    for name, extra in ON.items():
        ir = callgrind(case(runDir, name, extra))
        irs[name] = evolveIr(ir)
        line = {"benchmark": f"subModelCost/{name}",
                "ir_per_segment_step": irs[name]/(segs*STEPS), "ratio_to_none": irs[name]/base}
        if name == "eulerianFields":     # its work is at the write, outside evolve
            write = max((v for k, v in ir.items()
                         if k.startswith("Foam::fiberEulerianFields::write(")), default=0)
            line["write_ir_per_write_over_evolve_per_step"] = write/(base/STEPS)
        if name in ("contactFriction", "wall"):
            line["ratio_to_contact"] = irs[name]/irs["contact"]
        print(json.dumps(line), flush=True)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
