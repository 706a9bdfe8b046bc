#!/bin/bash
# A fiber driven into a wall is stopped by the wall contact; no segment is
# lost (check.py).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/setup.py" "$runDir" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir" || fail "no case"
runStep blockMesh
runStep fiberSeed
runStep fiberFoam

"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" || fail "check.py"
echo "wallStop: passed"
