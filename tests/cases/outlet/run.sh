#!/bin/bash
# Outlet (patch) handling: whole fibers are removed once all their segment
# centres are beyond the outlet, counted and logged (check.py).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/setup.py" "$runDir" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir" || fail "no case"
runStep blockMesh
runStep fiberSeed
runStep fiberFoam

"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" || fail "check.py"
echo "outlet: passed"
