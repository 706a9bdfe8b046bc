#!/bin/bash
# 2-D (one cell thick, empty patches): fibers move in the plane, none is
# deleted, z unchanged; foamToVTK reads status and hingeAngle.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam foamToVTK
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/setup.py" "$runDir" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir" || fail "no case"
runStep blockMesh
runStep fiberSeed
runStep fiberFoam
runStep foamToVTK
"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" || fail "check.py"
echo "twoD: passed"
