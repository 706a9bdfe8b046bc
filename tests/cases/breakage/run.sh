#!/bin/bash
# Breakage of a buckling fiber in planar extension: total length exact,
# fiber count up, unique ids, split families (see setup.py, check.py).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/setup.py" "$runDir" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir" || fail "no case"
runStep blockMesh
runStep fiberSeed
runStep fiberFoam
grep -q "broken hinges [1-9]" log.fiberFoam || fail "no broken hinge in the progress lines"
"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" || fail "check.py"
echo "breakage: passed"
