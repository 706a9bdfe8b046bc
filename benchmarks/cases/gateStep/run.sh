#!/bin/bash
#------------------------------------------------------------------------------
# fiberFoam gate benchmark (issue 10): the gateContraction tutorial's fiber
# run for ramie in Moplen 3307 (30 fibers, contacts, friction, walls,
# implicit bending, AB2 and breakage on, 2-D planar mode) with the per-phase
# profile on, to FIBERFOAM_BENCH_GATE_END (default 4 ms: 16,000 steps of
# 2.5e-7 s). Prints one JSON line, fiberFoamStep/gateContraction: the rate in
# segment-steps per CPU-second (the cloud's CPU time in evolve()) and the
# CPU seconds per step of every phase.
#   run.sh runDir [name filter regex]
#------------------------------------------------------------------------------
here="$(cd "${0%/*}" && pwd)" || exit 1
runDir="$1"
filter="${2:-.}"
echo "fiberFoamStep/gateContraction" | grep -Eq -- "$filter" || exit 0
endTime="${FIBERFOAM_BENCH_GATE_END:-0.004}"
PYTHON=/usr/bin/python3

fail()
{
    echo "gateStep: $*" >&2
    exit 1
}

tutorial="$here/../../../tutorials/gateContraction"
rm -rf "$runDir"
mkdir -p "$(dirname "$runDir")" || exit 1
cp -r "$tutorial" "$runDir" || fail "copy $tutorial"
foamDictionary -entry profile -set true "$runDir/fibers/constant/fiberCloudProperties" \
    >/dev/null || fail "profile true"
"$runDir/Allrun" -pairs "ramie-moplen3307" -endTime "$endTime" >"$runDir/log.Allrun" 2>&1 \
    || fail "the tutorial's Allrun ($runDir/log.Allrun)"
log="$runDir/fibers-ramie-moplen3307/log.fiberFoam"
"$PYTHON" - "$log" <<'PYEOF' || fail "no profile line in $log"
import json, re, sys
log = sys.argv[1]
text = open(log).read()
prof = [line for line in text.splitlines() if ": profile over " in line]
if not prof:
    sys.exit(1)
prof = prof[-1]
steps = int(re.search(r"profile over (\d+) steps", prof).group(1))
body = prof.split("CPU s per step:")[1]
phases = dict((k, float(v)) for k, v in
              re.findall(r"(\w+) ([-+0-9.eE]+)", body.split(";")[0]))
total = phases.pop("total")
rate = float(re.search(r"; ([-+0-9.eE]+) segment-steps per CPU-s", prof).group(1))
segs = re.findall(r"segments (\d+)", text)
broken = re.findall(r"broken hinges (\d+)", text)
line = {"benchmark": "fiberFoamStep/gateContraction", "segment_steps_per_cpu_s": rate,
        "cpu_s_per_step": total, "steps": steps,
        "segments": int(segs[-1]) if segs else None,
        "broken_hinges": int(broken[-1]) if broken else 0,
        "hydrodynamics": re.search(r"hydrodynamics: (\w+)", text).group(1),
        "interpolation": re.search(r"interpolation (\w+)", text).group(1)}
line.update({"cpu_s_per_step_" + k: v for k, v in phases.items()})
print(json.dumps(line))
PYEOF
