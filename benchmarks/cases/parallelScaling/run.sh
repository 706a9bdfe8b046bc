#!/bin/bash
#------------------------------------------------------------------------------
# fiberFoam strong scaling on 1 and 2 ranks (docs/parallel.md): the stepRate
# case (benchmarks/cases/stepRate: 1e5-cell periodic box, frozen 3-D periodic
# flow, slenderBody, cellCentreGradient, 25 000 fibers x 4 segments), the
# fibers seeded in the cellZone x in [0.06, 0.44] u [0.56, 0.94] so that no
# fiber is cut by the simple (2 1 1) decomposition (processor faces at
# x = 0.5 and, across the periodic pair, x = 0 = 1) nor reaches it in NSTEPS
# steps (<= 0.004 m per step: 10 steps 0.04 m < the 0.06 m margin). The same
# seeded case runs serially and with mpirun -np 2 fiberFoam -parallel twice:
# on the whole flow case (every processor reads it, the fiber cells mapped
# by cellProcAddressing) and, after decomposePar of the flow case with the
# fiber case's decomposeParDict, on its processorN parts (stage 2',
# docs/parallel.md); suffix _2d in the JSON.
# Prints one JSON line: wall seconds per step on 1 and 2 ranks (the progress
# line's, over the steps), the speed-up, the parallel efficiency T1/(2 T2),
# the master's CPU seconds per step (profile) and the communication and
# waiting share 1 - CPU/wall on the master, the segments per processor, the
# sample phase in CPU microseconds per segment-step (the master's segments),
# the CPU efficiency T1/(2 T2) from the CPU times, the load average.
#   run.sh runDir [name filter regex]
# Environment: FIBERFOAM_BENCH_STEPS (default 10), FIBERFOAM_BENCH_FIBERS
# (default 25000).
#------------------------------------------------------------------------------
here="$(cd "${0%/*}" && pwd)" || exit 1
runDir="$1"
filter="${2:-.}"
nSteps="${FIBERFOAM_BENCH_STEPS:-10}"
nFibers="${FIBERFOAM_BENCH_FIBERS:-25000}"
PYTHON=/usr/bin/python3
stepRate="$here/../stepRate/setup.py"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

echo "fiberFoamParallel/strongScaling" | grep -Eq -- "$filter" || exit 0

fail()
{
    echo "parallelScaling: $*" >&2
    exit 1
}

rm -rf "$runDir"
mkdir -p "$runDir/flow/system" "$runDir/flow/constant" "$runDir/flow/0" || exit 1
cd "$runDir" || exit 1
"$PYTHON" "$stepRate" flow flow 50 50 40 || fail "setup.py flow"
(cd flow && blockMesh >log.blockMesh 2>&1) || fail "blockMesh (flow/log.blockMesh)"

dir=serial
mkdir -p "$dir/system" "$dir/constant" || exit 1
cp -r flow/constant/polyMesh "$dir/constant/" || exit 1
"$PYTHON" "$stepRate" fibers "$dir" cellCentreGradient slenderBody "$nFibers" "$nSteps" \
    || fail "setup.py fibers"
(
    cd "$dir" || exit 1
    cat > system/topoSetDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object topoSetDict; }
actions
(
    { name slabs; type cellSet; action new; source boxToCell;
      boxes ((0.06 -1 -1) (0.44 2 2) (0.56 -1 -1) (0.94 2 2)); }
    { name slabs; type cellZoneSet; action new; source setToCellZone; set slabs; }
);
DICT
    cat > system/decomposeParDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
DICT
    sed -i 's/^method .*box;/method          cellZone;/; s/^boxCoeffs .*/cellZoneCoeffs  { name slabs; }/' \
        system/fiberSeedDict
    topoSet >log.topoSet 2>&1 || fail "topoSet ($dir/log.topoSet)"
    fiberSeed >log.fiberSeed 2>&1 || fail "fiberSeed ($dir/log.fiberSeed)"
) || exit 1
cp -r serial par
cp -r serial parFlow
(cd serial && fiberFoam >log.fiberFoam 2>&1) || fail "serial fiberFoam (serial/log.fiberFoam)"
# 2 ranks: the whole flow case (undecomposed), then its decomposed parts
runPar()  # <case>
{
    (
        cd "$1" || exit 1
        decomposePar >log.decomposePar 2>&1 || fail "decomposePar ($1/log.decomposePar)"
        mpirun --oversubscribe -np 2 fiberFoam -parallel >log.fiberFoam 2>&1 \
            || fail "mpirun fiberFoam -parallel ($1/log.fiberFoam)"
    ) || exit 1
}
runPar par
cp serial/system/decomposeParDict flow/system/ || exit 1
(cd flow && decomposePar -latestTime >log.decomposePar 2>&1) \
    || fail "decomposePar of the flow case (flow/log.decomposePar)"
runPar parFlow
grep -q "each processor reads its processorN part" parFlow/log.fiberFoam \
    || fail "the run on the decomposed flow case did not read its parts (parFlow/log.fiberFoam)"

"$PYTHON" - serial/log.fiberFoam par/log.fiberFoam parFlow/log.fiberFoam "$nSteps" <<'PYEOF' || fail "no progress or profile line"
import json, re, sys
logs, nSteps = sys.argv[1:4], int(sys.argv[4])
out = {"benchmark": "fiberFoamParallel/strongScaling", "steps": nSteps,
       "cells": 100000, "mode": "cellCentreGradient", "hydrodynamics": "slenderBody"}
for n, log in zip(("1", "2", "2d"), logs):
    text = open(log).read()
    wall = re.findall(r"wall time per step ([-+0-9.eE]+) s", text)
    prof = re.findall(r"profile over \d+ steps, CPU s per step:.* total ([-+0-9.eE]+)", text)
    sample = re.findall(r"profile over \d+ steps, CPU s per step:.* sample ([-+0-9.eE]+)", text)
    segs = re.findall(r"segments (\d+)", text)
    if not wall or not prof:
        sys.exit(1)
    out[f"wall_s_per_step_{n}"] = float(wall[-1])
    out[f"master_cpu_s_per_step_{n}"] = float(prof[-1])
    out[f"master_cpu_s_per_step_sample_{n}"] = float(sample[-1])
    out[f"comm_and_wait_share_{n}"] = 1 - float(prof[-1])/float(wall[-1])
    out["segments"] = int(segs[-1])
    # the master's segments: the first of the per-processor list
    mine = out["segments"]
    m = re.search(r"segments per processor ([^,]+),", text)
    if m:
        out["segments_per_processor"] = m.group(1)
        g = m.group(1)     # (49912 50088), or 2{50000} when equal
        u = re.search(r"\{(\d+)\}", g)
        mine = int(u.group(1)) if u else int(re.findall(r"\d+", g.split("(")[-1])[0])
    out[f"sample_us_per_segment_step_{n}"] = 1e6*float(sample[-1])/mine
    path = re.search(r"flow mesh \d+ cells, ([^;]+);", text)
    if path:
        out[f"sample_path_{n}"] = path.group(1)
for n in ("2", "2d"):
    out[f"speedup_{n}"] = out["wall_s_per_step_1"]/out[f"wall_s_per_step_{n}"]
    out[f"parallel_efficiency_{n}"] = out[f"speedup_{n}"]/2
# On a shared machine the wall times hold the other jobs' load: the CPU
# efficiency (serial CPU / (2 x the master's CPU)) is the scaling of the
# work itself, and without the flow sample (a whole-flow octree search in
# parallel, the fiber cells in serial: docs/parallel.md)
c1 = out["master_cpu_s_per_step_1"]
s1 = out["master_cpu_s_per_step_sample_1"]
for n in ("2", "2d"):
    c2 = out[f"master_cpu_s_per_step_{n}"]
    s2 = out[f"master_cpu_s_per_step_sample_{n}"]
    out[f"cpu_parallel_efficiency_{n}"] = c1/(2*c2)
    out[f"cpu_parallel_efficiency_{n}_without_sample"] = (c1 - s1)/(2*(c2 - s2))
out["target_parallel_efficiency_2"] = 0.85
out["loadavg"] = float(open("/proc/loadavg").read().split()[0])
print(json.dumps(out))
PYEOF
