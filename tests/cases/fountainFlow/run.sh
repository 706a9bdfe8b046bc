#!/bin/bash
# The interFoam fountain flow of tutorials/fountainFlow at the test size
# (30 x 12 cells, the piston's frame: mold walls at -V, the piston a fixed
# wall; 0.02 s, written every 1 ms, in which the front moves at most
# V x 1 ms = 0.3 cells), 30 carbon fibers in a cluster in the polymer, no
# contacts, the free-surface rule on (freeSurface alphaProjection):
#  1. interFoam 0 -> 2 ms without fibers (the start from rest: U jumps from
#     0 to the Stokes flow in the first step, which no linear
#     interpolation between writes follows), then the fibers seeded at
#     2 ms and moved live inside interFoam (fiberCloud function object) to
#     0.02 s;
#  2. fiberFoam with flowProvider timeSeries over the written times of that
#     run, from the same fibers at 2 ms;
#  3. fibers stay in the polymer: at every write time of both runs the
#     cloud's own check (every segment centre at alpha.polymer >= 0.5,
#     interpolated at the fiber's time) is logged, and no segment is in
#     the gas phase;
#  4. compare.py: the centres of mass of the fibers more than 2 cells from
#     alpha = 0.5 agree within the bound derived from the time
#     interpolation error and the write interval (compare.py's header),
#     and a control: the fibers in the flow frozen at 2 ms exceed it.
# The free-surface rule itself: freeSurface.sh (test case/freeSurface).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh setFields foamDictionary fiberSeed fiberFoam interFoam postProcess
tut="$testDir/../../../tutorials/fountainFlow"
rm -rf "$runDir"; mkdir -p "$runDir"; cd "$runDir" || fail "cannot enter $runDir"
tStart=0.002
endTime=0.02

"$PYTHON" "$tut/fountainCase.py" case flow test || fail "fountainCase.py case"
(
    cd flow || exit 1
    runStep blockMesh
    cp 0/alpha.polymer.orig 0/alpha.polymer
    runStep setFields
    runStep postProcess -func writeCellCentres -time 0
    foamDictionary -entry endTime -set $tStart system/controlDict >/dev/null || fail "endTime"
    runStep -s develop interFoam
    "$PYTHON" "$tut/fountainCase.py" fibers . test live || fail "fountainCase.py fibers"
    for e in "startTime $tStart" "endTime $endTime"
    do
        foamDictionary -entry "${e%% *}" -set "${e#* }" system/controlDict >/dev/null || fail "${e%% *}"
    done
    runStep fiberSeed
    [ -f "$tStart/lagrangian/fiberCloud/positions" ] || fail "fiberSeed wrote no cloud at $tStart"
    runStep interFoam
) || fail "flow"

mkdir -p series/constant series/system
(
    cd series || exit 1
    cp -r ../flow/constant/polyMesh constant/
    cp ../flow/system/fvSchemes ../flow/system/fvSolution system/
    "$PYTHON" "$tut/fountainCase.py" fibers . test series:../flow || fail "fountainCase.py fibers"
    foamDictionary -entry startTime -set $tStart system/controlDict >/dev/null || fail "startTime"
    mkdir -p $tStart && cp -r ../flow/$tStart/lagrangian $tStart/
    runStep fiberFoam
) || fail "series"

# 3. In the polymer at every write time (18 writes 3 ms .. 20 ms)
for log in flow/log.interFoam series/log.fiberFoam
do
    n=$(grep -c "free surface alpha.polymer = 0.5: [0-9]* segment centres, lowest alpha.polymer" $log)
    [ "$n" -ge 18 ] || fail "$log: $n write-time free-surface checks, expected 18"
    "$PYTHON" - $log <<'PY' || fail "$log: a segment centre below alpha 0.5"
import re, sys
v = [float(a) for a in re.findall(r"lowest alpha.polymer (\S+);", open(sys.argv[1]).read())]
p = sum(int(a) for a in re.findall(r"; (\d+) fiber steps projected", open(sys.argv[1]).read()))
print(f"{sys.argv[1]}: {len(v)} write-time checks, lowest alpha.polymer at a segment centre {min(v):.6g},"
      f" {p} fiber steps projected back")
sys.exit(0 if min(v) >= 0.5 else 1)
PY
    if grep -q "gas phase" $log; then fail "$log: segments in the gas phase"; fi
done

# 4. live and timeSeries agree within the derived bound
"$PYTHON" "$testDir/compare.py" flow series || fail "compare.py: live and timeSeries differ beyond the bound"

# The bound discriminates: the same fibers in the flow frozen at 2 ms
# (flowProvider frozen, which ignores the flow's evolution) must exceed it
cp -r series frozenStart
(
    cd frozenStart || exit 1
    find . -maxdepth 1 -name '0.*' ! -name "$tStart" -exec rm -rf {} +
    rm -rf postProcessing log.*
    foamDictionary -entry flowProvider -set \
        "{ model frozen; frozenCoeffs { case \"../flow\"; time $tStart; interpolation cellPoint; } }" \
        constant/fiberCloudProperties >/dev/null || fail "frozen"
    runStep fiberFoam
) || fail "frozenStart"
if "$PYTHON" "$testDir/compare.py" flow frozenStart > frozenStart/log.compare
then
    cat frozenStart/log.compare; fail "the flow frozen at $tStart agrees with the live run within the bound: the test cannot tell"
fi
echo "frozen at $tStart (control): $(tail -1 frozenStart/log.compare)"
echo "fountainFlow: passed"
