#!/bin/bash
# 2-D with contacts, friction and walls (issue 9, defect 2): on a
# one-cell-thick mesh (empty front and back) 30 coplanar fibers tumble and
# collide in a shear flow between walls (setup.py); then the same with two
# crossed pairs added (full overlap at the start, a soft contact law), and
# the first case seeded out of the plane (projected at the first step). Every
# direction must stay in the plane, every centre in the mid-plane, every
# chain closed, the total length conserved and no two fibers crossing, at
# every write (check.py).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
for variant in touching crossing tilted
do
    "$PYTHON" "$testDir/setup.py" "$runDir/$variant" "$testDir/../fiberCases" "$variant" \
        || fail "setup.py $variant"
    cd "$runDir/$variant" || fail "no case $variant"
    runStep blockMesh
    runStep fiberSeed
    runStep fiberFoam
    "$PYTHON" "$testDir/check.py" "$runDir/$variant" "$testDir/../fiberCases" "$variant" \
        || fail "check.py $variant"
done
echo "twoDContact: passed"
