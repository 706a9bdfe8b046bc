#!/bin/bash
# Dense contacts at gdot dt = 0.01 with the implicit treatment: no overlap
# beyond the stated bound, no fiber through the walls, segments and length
# conserved (check.py derives the bound). A run directory whose name ends in
# 35 runs the planar bundles at 35 %, any other the random 3-D cell at 16 %.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

mode=random16
case "$runDir" in
    *35) mode=planar35 ;;
esac
requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/setup.py" "$runDir" "$testDir/../fiberCases" "$mode" || fail "setup.py"
cd "$runDir" || fail "no case"
runStep blockMesh
runStep fiberSeed
runStep fiberFoam
"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" || fail "check.py"
echo "denseContact $mode: passed"
