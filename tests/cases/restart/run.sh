#!/bin/bash
# Restart bit for bit: run 0 -> 1 uninterrupted (binary output at 0.5 and 1),
# then restart a copy from 0.5 to 1; every Lagrangian field and the
# fiberCloudState at time 1 must be byte-identical (cmp). Contacts, friction,
# walls, explicit bending and AB2 are on; two hinges break after the restart
# time (breakage period 3: the step counter, the next fiber id and the split
# families must all be restored).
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

n=0
for f in "$runDir"/full/1/lagrangian/fiberCloud/* "$runDir"/full/1/uniform/lagrangian/fiberCloud/*
do
    g="$runDir/restarted/${f#"$runDir"/full/}"
    cmp "$f" "$g" || fail "$(basename "$f") differs after the restart"
    n=$((n + 1))
done
[ "$n" -ge 15 ] || fail "only $n files compared"
echo "restart: $n files at time 1 identical byte for byte"
