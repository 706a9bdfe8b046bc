#!/bin/bash
# The profile switch (fiberCloudProperties "profile"): the step benchmark's
# case (benchmarks/cases/stepRate/setup.py) at small size, 8 x 8 x 8 cells,
# 200 fibers, 20 steps, for each interpolation mode with profile on and off.
# Asserts: with profile on, a profile line with every phase, each >= 0,
# that sum to the total (to the 10 printed digits) and a positive rate;
# with profile off, no profile line; and the written cloud of both runs is
# identical file by file (cmp): the timers change no result.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary fiberSeed fiberFoam
setup="$FIBERFOAM_DIR/benchmarks/cases/stepRate/setup.py"
rm -rf "$runDir" && mkdir -p "$runDir/flow/system" "$runDir/flow/constant" "$runDir/flow/0"
cd "$runDir" || fail "no run directory"
"$PYTHON" "$setup" flow flow 8 8 8 || fail "setup.py flow"
(cd flow && runStep blockMesh) || fail "blockMesh"

for mode in cellCentreGradient cellPoint
do
    hydro=slenderBody
    [ "$mode" = cellPoint ] && hydro=beadChain
    for profile in true false
    do
        dir="fibers-$mode-$profile"
        mkdir -p "$dir/system" "$dir/constant" || fail "mkdir $dir"
        cp -r flow/constant/polyMesh "$dir/constant/" || fail "polyMesh"
        "$PYTHON" "$setup" fibers "$dir" "$mode" "$hydro" 200 20 || fail "setup.py fibers"
        (
            cd "$dir" || exit 1
            foamDictionary -entry profile -set "$profile" constant/fiberCloudProperties \
                >/dev/null || fail "$dir: profile"
            foamDictionary -entry logInterval -set 10 constant/fiberCloudProperties \
                >/dev/null || fail "$dir: logInterval"
            foamDictionary -entry writeInterval -set 20 system/controlDict \
                >/dev/null || fail "$dir: writeInterval"
            runStep fiberSeed
            runStep fiberFoam
        ) || fail "$dir"
    done
    on="fibers-$mode-true"
    off="fibers-$mode-false"
    grep -q "profile over" "$off/log.fiberFoam" && fail "$off: a profile line with profile off"
    "$PYTHON" - "$on/log.fiberFoam" <<'PYEOF' || fail "$on: profile line"
import re, sys
lines = [l for l in open(sys.argv[1]) if ": profile over " in l]
assert len(lines) == 2, f"expected 2 profile lines (steps 10, 20), found {len(lines)}"
body = lines[-1].split("CPU s per step:")[1]
vals = dict((k, float(v)) for k, v in re.findall(r"(\w+) ([-+0-9.eE]+)", body.split(";")[0]))
phases = ["gather", "contacts", "sample", "solve", "breakage", "scatter", "log"]
assert all(p in vals for p in phases + ["total"]), f"missing phases in {vals}"
assert all(vals[p] >= 0 for p in phases), f"negative phase time in {vals}"
# The line prints 12 significant digits: the sum matches to 1e-9 relative
s = sum(vals[p] for p in phases)
assert abs(s - vals["total"]) <= 1e-9*vals["total"], f"sum {s} != total {vals['total']}"
rate = float(re.search(r"; ([-+0-9.eE]+) segment-steps per CPU-s", lines[-1]).group(1))
assert rate > 0 and "profile over 20 steps" in lines[-1], lines[-1]
print(f"profile: {lines[-1].strip()}")
PYEOF
    n=0
    for f in "$on"/0.8/lagrangian/fiberCloud/*
    do
        cmp -s "$f" "$off/0.8/lagrangian/fiberCloud/${f##*/}" \
            || fail "$mode: ${f##*/} differs between profile on and off"
        n=$((n + 1))
    done
    [ "$n" -ge 10 ] || fail "$mode: only $n cloud files written at 0.8"
    echo "$mode: profile on/off identical ($n files)"
done
echo "profileSwitch: passed"
