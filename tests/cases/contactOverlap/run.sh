#!/bin/bash
# Dense shear with contacts: no overlap below 2a - delta (check.py derives
# delta from the load bound and the excluded-volume law).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/setup.py" "$runDir" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir" || fail "no case"
runStep blockMesh
runStep fiberSeed
runStep fiberFoam
"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" || fail "check.py"
echo "contactOverlap: passed"
