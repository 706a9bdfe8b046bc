#!/bin/bash
# outletPatches: the outlets are the patches of type patch with outflow (an
# inlet and a tangential patch are not), or the list outletPatches; a fiber
# beyond a boundary that is no outlet is parked (status 3), warned once and
# counted apart; every fiber removed at an outlet or crossing a plane or a
# faceZone is a row of postProcessing/fiberCloud/0/crossings_<name>.csv
# (check.py).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh topoSet fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
for mode in default listed; do
    extra=""
    [ "$mode" = listed ] && extra="outletPatches (\"in.*\");"
    "$PYTHON" "$testDir/setup.py" "$runDir/$mode" "$testDir/../fiberCases" "$extra" \
        || fail "setup.py $mode"
    (cd "$runDir/$mode" && blockMesh > log.blockMesh 2>&1 && topoSet > log.topoSet 2>&1 \
        && fiberSeed > log.fiberSeed 2>&1 \
        && fiberFoam > log.fiberFoam 2>&1) || fail "$mode: a run failed (logs in $runDir/$mode)"
done

# A name that matches no patch stops, naming the keyword
"$PYTHON" "$testDir/setup.py" "$runDir/unknown" "$testDir/../fiberCases" "outletPatches (outflow);" \
    || fail "setup.py unknown"
cd "$runDir/unknown" || fail "no case"
runStep blockMesh
runStep fiberSeed
if fiberFoam > log.fiberFoam 2>&1; then
    fail "unknown: outletPatches (outflow) ran"
fi
grep -q "outletPatches: outflow matches no patch" log.fiberFoam \
    || fail "unknown: no message naming outletPatches (log.fiberFoam)"

"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" || fail "check.py"
echo "outletPatches: passed"
