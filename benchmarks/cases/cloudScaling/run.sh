#!/bin/bash
#------------------------------------------------------------------------------
# fiberFoam cloud-scaling benchmark (issue 13, section 1): the cost per
# segment-step and the memory per segment on one fixed mesh, the stepRate
# case's 1e5-cell periodic box and frozen flow (../stepRate/setup.py),
# cellCentreGradient + slenderBody (FIBERFOAM_BENCH_CLOUD_MODE=cellPoint:
# + beadChain), dataPath persistent, for clouds of 1, 250, 2500 and 25000
# fibers x 4 segments (1e3 to 1e5 segments; FIBERFOAM_BENCH_CLOUD_1E6=1 adds
# 250000 fibers, 1e6 segments: about 3 min more). Each run takes
# FIBERFOAM_BENCH_CLOUD_STEPS steps (default 10) with the profile on.
# - The 1-fiber run's CPU s per step is the per-step cost that scales with
#   the mesh, not the cloud (cpu_s_per_step_mesh); every size reports its
#   CPU s per step, per segment-step raw (us_per_segment_step) and less the
#   mesh part (us_per_segment_step_cloud).
# - Memory: the peak RSS of the whole fiberFoam process (/usr/bin/time %M)
#   of each size; kib_per_segment is the difference between the two
#   largest clouds over their segment difference (same mesh, same flow).
# Prints one JSON line per size, cloudScaling/<segments>, and a summary,
# cloudScaling/summary: the largest over the smallest cloud cost per
# segment-step for 1e3 segments and up (target <= 1.5) and the KiB per
# segment (target <= 1).
#   run.sh runDir [name filter regex]
#------------------------------------------------------------------------------
here="$(cd "${0%/*}" && pwd)" || exit 1
runDir="$1"
filter="${2:-.}"
echo "cloudScaling" | grep -Eq -- "$filter" || exit 0
nSteps="${FIBERFOAM_BENCH_CLOUD_STEPS:-10}"
mode="${FIBERFOAM_BENCH_CLOUD_MODE:-cellCentreGradient}"
hydro=slenderBody
[ "$mode" = cellPoint ] && hydro=beadChain
sizes="1 250 2500 25000"
[ "${FIBERFOAM_BENCH_CLOUD_1E6:-0}" = 1 ] && sizes="$sizes 250000"
PYTHON=/usr/bin/python3
setup="$here/../stepRate/setup.py"

fail()
{
    echo "cloudScaling: $*" >&2
    exit 1
}

[ -x /usr/bin/time ] || fail "/usr/bin/time (GNU time) is needed for the peak RSS"
rm -rf "$runDir"
mkdir -p "$runDir/flow/system" "$runDir/flow/constant" "$runDir/flow/0" || exit 1
cd "$runDir" || exit 1
"$PYTHON" "$setup" flow flow 50 50 40 || fail "setup.py flow"
(cd flow && blockMesh >log.blockMesh 2>&1) || fail "blockMesh (flow/log.blockMesh)"

for n in $sizes
do
    dir="fibers-$n"
    mkdir -p "$dir/system" "$dir/constant" || exit 1
    cp -r flow/constant/polyMesh "$dir/constant/" || exit 1
    "$PYTHON" "$setup" fibers "$dir" "$mode" "$hydro" "$n" "$nSteps" \
        || fail "setup.py fibers $n"
    echo "dataPath persistent;" >> "$dir/constant/fiberCloudProperties"
    (
        cd "$dir" || exit 1
        fiberSeed >log.fiberSeed 2>&1 || fail "fiberSeed ($dir/log.fiberSeed)"
        /usr/bin/time -f "peakRSS_kB %M" -o rss.txt fiberFoam >log.fiberFoam 2>&1 \
            || fail "fiberFoam ($dir/log.fiberFoam)"
    ) || exit 1
done

"$PYTHON" - "$mode" "$sizes" <<'PYEOF' || fail "parsing the runs"
import json, re, sys
mode, sizes = sys.argv[1], [int(s) for s in sys.argv[2].split()]
runs = []
for n in sizes:
    d = f"fibers-{n}"
    prof = [l for l in open(f"{d}/log.fiberFoam") if ": profile over " in l]
    if not prof:
        sys.exit(f"no profile line in {d}/log.fiberFoam")
    total = float(re.search(r", total ([-+0-9.eE]+);", prof[-1]).group(1))
    segs = int(re.findall(r"(\d+) fibers, (\d+) segments",
                          open(f"{d}/log.fiberFoam").read())[-1][1])
    rss = int(re.search(r"peakRSS_kB (\d+)", open(f"{d}/rss.txt").read()).group(1))
    runs.append((n, segs, total, rss))
mesh = runs[0][2]
lines, costs = [], []
for n, segs, total, rss in runs:
    line = {"benchmark": f"cloudScaling/{segs}", "mode": mode, "fibers": n,
            "segments": segs, "cells": 100000, "cpu_s_per_step": total,
            "cpu_s_per_step_mesh": mesh,
            "us_per_segment_step": 1e6*total/segs, "peak_rss_kib": rss}
    if n != sizes[0]:
        line["us_per_segment_step_cloud"] = 1e6*(total - mesh)/segs
        if segs >= 1000:
            costs.append(line["us_per_segment_step_cloud"])
    print(json.dumps(line))
(_, s1, _, r1), (_, s2, _, r2) = runs[-2], runs[-1]
print(json.dumps({
    "benchmark": "cloudScaling/summary", "mode": mode,
    "cost_ratio_max_over_min": max(costs)/min(costs) if costs else None,
    "target_cost_ratio": 1.5,
    "segments_range": [runs[1][1], runs[-1][1]],
    "kib_per_segment": (r2 - r1)/(s2 - s1), "target_kib_per_segment": 1.0,
    "rss_segments": [s1, s2]}))
PYEOF
