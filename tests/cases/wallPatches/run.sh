#!/bin/bash
# wallPatches: contact with curved, non-convex walls (a step channel with a
# curved floor): no segment lost or beyond a wall, axis-wall distance above
# the excluded-volume bound; and a flat-wall case gives the wallPlanes
# trajectories (check.py).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
for c in step flatPlanes flatPatches
do
    "$PYTHON" "$testDir/setup.py" "$runDir/$c" "$testDir/../fiberCases" "$c" \
        || fail "setup.py $c"
    (
        cd "$runDir/$c" || fail "no case $c"
        runStep blockMesh
        runStep fiberSeed
        runStep fiberFoam
    ) || fail "case $c"
done

"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" || fail "check.py"
echo "wallPatches: passed"
