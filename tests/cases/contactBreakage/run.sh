#!/bin/bash
# Contacts, friction, walls and breakage together (issue 9, defect 1):
# flexible fibers in a sheared, periodic box with walls break at many
# hinges, also across the periodic faces; no segment may exceed the velocity
# bound, jump, or be parked beyond a wall, the total length is conserved,
# and the breakage event log has one line per broken hinge (setup.py,
# check.py).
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
echo "contactBreakage: passed"
