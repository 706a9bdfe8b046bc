#!/bin/bash
#------------------------------------------------------------------------------
# fiberFoam step-rate benchmark: a 1e5-cell periodic box (blockMesh) with a
# frozen 3-D periodic flow and a Bird-Carreau viscosity (setup.py), 25 000
# fibers x 4 segments seeded with fiberSeed, fiberFoam for NSTEPS steps with
# the per-phase profile on, once per interpolation mode:
#   fiberFoamStep/cellCentreGradient   slenderBody (2 Gauss points/segment)
#   fiberFoamStep/cellPoint            beadChain (every bead: 5/segment)
# Prints one JSON line per mode: the rate in segment-steps per CPU-second
# (the cloud's own CPU time in evolve(), from the profile) and the CPU
# seconds per step of every phase.
#   run.sh runDir [name filter regex]
# Environment: FIBERFOAM_BENCH_STEPS (default 20), FIBERFOAM_BENCH_FIBERS
# (default 25000), FIBERFOAM_BENCH_PERF=1 also records the run with perf
# (perf.report.txt in the mode's case directory),
# FIBERFOAM_BENCH_DATAPATHS (default "persistent"; "persistent particles"
# also runs the old path, dataPath particles, in the same call: its lines
# are fiberFoamStep/<mode>/particles).
#------------------------------------------------------------------------------
here="$(cd "${0%/*}" && pwd)" || exit 1
runDir="$1"
filter="${2:-.}"
nSteps="${FIBERFOAM_BENCH_STEPS:-20}"
nFibers="${FIBERFOAM_BENCH_FIBERS:-25000}"
PYTHON=/usr/bin/python3

modes=""
for mode in cellCentreGradient cellPoint
do
    if echo "fiberFoamStep/$mode" | grep -Eq -- "$filter"
    then
        modes="$modes $mode"
    fi
done
[ -n "$modes" ] || exit 0

fail()
{
    echo "stepRate: $*" >&2
    exit 1
}

rm -rf "$runDir"
mkdir -p "$runDir/flow/system" "$runDir/flow/constant" "$runDir/flow/0" || exit 1
cd "$runDir" || exit 1
"$PYTHON" "$here/setup.py" flow flow 50 50 40 || fail "setup.py flow"
(cd flow && blockMesh >log.blockMesh 2>&1) || fail "blockMesh (flow/log.blockMesh)"

for run in $modes
do
  for dataPath in ${FIBERFOAM_BENCH_DATAPATHS:-persistent}
  do
    mode="$run"
    hydro=slenderBody
    [ "$mode" = cellPoint ] && hydro=beadChain
    dir="fibers-$mode-$dataPath"
    name="$mode"
    [ "$dataPath" = persistent ] || name="$mode/$dataPath"
    mkdir -p "$dir/system" "$dir/constant" || exit 1
    cp -r flow/constant/polyMesh "$dir/constant/" || exit 1
    "$PYTHON" "$here/setup.py" fibers "$dir" "$mode" "$hydro" "$nFibers" "$nSteps" \
        || fail "setup.py fibers $mode"
    echo "dataPath $dataPath;" >> "$dir/constant/fiberCloudProperties"
    (
        cd "$dir" || exit 1
        fiberSeed >log.fiberSeed 2>&1 || fail "fiberSeed ($dir/log.fiberSeed)"
        if [ "${FIBERFOAM_BENCH_PERF:-0}" = 1 ] && command -v perf >/dev/null
        then
            perf record -g -o perf.data fiberFoam >log.fiberFoam 2>&1 \
                || fail "fiberFoam under perf ($dir/log.fiberFoam)"
            perf report -i perf.data --no-children --percent-limit 1 --stdio \
                >perf.report.txt 2>/dev/null
        else
            fiberFoam >log.fiberFoam 2>&1 || fail "fiberFoam ($dir/log.fiberFoam)"
        fi
    ) || exit 1
    "$PYTHON" - "$dir/log.fiberFoam" "$mode" "$hydro" "$nFibers" "$name" <<'PYEOF' || fail "no profile line in $dir/log.fiberFoam"
import json, re, sys
log, mode, hydro, nFibers, name = sys.argv[1:6]
prof = None
for line in open(log):
    if ": profile over " in line:
        prof = line
if prof is None:
    sys.exit(1)
steps = int(re.search(r"profile over (\d+) steps", prof).group(1))
body = prof.split("CPU s per step:")[1]
phases = dict((k, float(v)) for k, v in
              re.findall(r"(\w+) ([-+0-9.eE]+)", body.split(";")[0]))
total = phases.pop("total")
rate = float(re.search(r"; ([-+0-9.eE]+) segment-steps per CPU-s", prof).group(1))
segs = re.findall(r"segments (\d+)", open(log).read())
line = {"benchmark": "fiberFoamStep/" + name, "segment_steps_per_cpu_s": rate,
        "cpu_s_per_step": total, "steps": steps, "fibers": int(nFibers),
        "segments": int(segs[-1]) if segs else None, "cells": 100000,
        "hydrodynamics": hydro,
        "target_segment_steps_per_cpu_s":
            1e6 if mode == "cellCentreGradient" else 5e5}
line.update({"cpu_s_per_step_" + k: v for k, v in phases.items()})
walk = re.findall(r"segment cell walks (\d+), findCell fallbacks (\d+), "
                  r"fiber steps on the particle path (\d+)", open(log).read())
if walk:
    w, fb, pp = map(int, walk[-1])
    line.update({"cell_walks": w, "findcell_fallbacks": fb,
                 "fiber_steps_particle_path": pp})
print(json.dumps(line))
PYEOF
  done
done
