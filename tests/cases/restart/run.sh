#!/bin/bash
# Restart bit for bit: run 0 -> 1 uninterrupted (binary output at 0.5 and 1),
# then restart a copy from 0.5 to 1; every Lagrangian field and the
# fiberCloudState at time 1 must be byte-identical (cmp). Contacts, friction,
# walls, explicit bending and AB2 are on; two hinges break after the restart
# time (breakage period 3: the step counter, the next fiber id and the split
# families must all be restored).
# Then the same with an unsteady flow (flowProvider timeSeries over a shear
# rate that changes in time, unsteadyFlow.py): the restarted run must sample
# the flow at exactly the times of the uninterrupted run (the cloud's clock
# in fiberCloudState, not the time name 0.5: the uninterrupted run is at
# 100 x 0.005 = 0.5000000000000003). Control: the same restart with the
# clock removed from the state must differ (the test can fail).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/setup.py" "$runDir/full" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir/full" || fail "no case"
runStep blockMesh
runStep fiberSeed
runStep fiberFoam
grep -q "contacts [1-9]" log.fiberFoam || fail "no contact in the run (the test needs some)"
[ -d 0.5/lagrangian/fiberCloud ] && [ -d 1/lagrangian/fiberCloud ] || fail "times 0.5 and 1 not written"

cp -r "$runDir/full" "$runDir/restarted"
cd "$runDir/restarted" || fail "no copy"
rm -rf 1 log.fiberFoam
foamDictionary -entry startFrom -set latestTime system/controlDict >/dev/null || fail "foamDictionary"
runStep fiberFoam
grep -q "restart state from" log.fiberFoam || fail "the restart did not read fiberCloudState"
grep -q "time 0.5, fibers 4,.* broken hinges 0" "$runDir/full/log.fiberFoam" \
    && grep -q "time 1, fibers 6,.* broken hinges 2" log.fiberFoam \
    || fail "expected two hinges to break between 0.5 and 1 (new ids, split families after the restart)"

# Files at time 1 of case $1 that differ from case $2 (nCompared, nDiffer)
compareAt1()
{
    local f g n=0 d=0
    for f in "$runDir/$1"/1/lagrangian/fiberCloud/* "$runDir/$1"/1/uniform/lagrangian/fiberCloud/*
    do
        g="$runDir/$2/${f#"$runDir/$1"/}"
        n=$((n + 1))
        if ! cmp -s "$f" "$g"
        then
            d=$((d + 1))
            echo "    differs: ${f#"$runDir/$1"/}" 1>&2
        fi
    done
    echo "$n $d"
}

read -r n d < <(compareAt1 full restarted)
[ "$d" -eq 0 ] || fail "$d of $n files differ after the restart (steady flow)"
[ "$n" -ge 15 ] || fail "only $n files compared"
echo "restart: $n files at time 1 identical byte for byte (steady flow)"

# Unsteady flow: timeSeries over a time-varying shear
"$PYTHON" "$testDir/setup.py" "$runDir/uFull" "$testDir/../fiberCases" || fail "setup.py (unsteady)"
(
    cd "$runDir/uFull" || exit 1
    runStep blockMesh
    "$PYTHON" "$testDir/unsteadyFlow.py" . "$runDir/flow" || fail "unsteadyFlow.py"
    runStep fiberSeed
    runStep fiberFoam
    grep -q "4 times 0 .. 1" log.fiberFoam || fail "unsteady: timeSeries did not list the 4 flow times"
    state=0.5/uniform/lagrangian/fiberCloud/fiberCloudState
    grep -q "timeHex *\"0x1.*p-1\"" "$state" && ! grep -q "timeHex *\"0x1p-1\"" "$state" \
        || { cat "$state"; fail "unsteady: the clock at 0.5 is not the accumulated 100 x 0.005 (0.5 + ulps)"; }
) || fail "unsteady uninterrupted run"
for c in uRestarted uNoClock
do
    cp -r "$runDir/uFull" "$runDir/$c"
    (
        cd "$runDir/$c" || exit 1
        rm -rf 1 log.fiberFoam
        foamDictionary -entry startFrom -set latestTime system/controlDict >/dev/null || fail "foamDictionary"
        if [ "$c" = uNoClock ]
        then
            foamDictionary -entry time -remove 0.5/uniform/lagrangian/fiberCloud/fiberCloudState >/dev/null \
                || fail "remove the clock"
        fi
        runStep fiberFoam
        grep -q "restart state from" log.fiberFoam || fail "$c: the restart did not read fiberCloudState"
    ) || fail "$c"
done
grep -q "clock 0x" "$runDir/uRestarted/log.fiberFoam" || fail "unsteady: the restart did not report the clock"
read -r n d < <(compareAt1 uFull uRestarted)
[ "$d" -eq 0 ] || fail "$d of $n files differ after the restart (unsteady flow)"
[ "$n" -ge 15 ] || fail "only $n files compared (unsteady)"
read -r n2 d2 < <(compareAt1 uFull uNoClock 2>/dev/null)
[ "$d2" -gt 0 ] || fail "control: the restart at the time name's value (clock removed) gave the same files: the test cannot tell"
# A clock that is not this time's (a state copied from 0.45) must stop the run
cp -r "$runDir/uFull" "$runDir/uBadClock"
(
    cd "$runDir/uBadClock" || exit 1
    rm -rf 1 log.fiberFoam
    foamDictionary -entry startFrom -set latestTime system/controlDict >/dev/null || fail "foamDictionary"
    foamDictionary -entry time -set 0.45 0.5/uniform/lagrangian/fiberCloud/fiberCloudState >/dev/null \
        || fail "set the clock"
    if fiberFoam > log.fiberFoam 2>&1
    then
        fail "fiberFoam restarted with a clock 0.05 s off the time"
    fi
    grep -q "more than the rounding of the time name" log.fiberFoam \
        || { tail -20 log.fiberFoam; fail "bad clock: no message naming the clock and the time"; }
) || fail "bad clock"
echo "restart: $n files at time 1 identical byte for byte (unsteady flow, timeSeries);"\
     "without the clock $d2 of $n2 differ"
