#!/bin/bash
# The shear cell at 16 % (tutorials/shearCell, a cell of half the side: 94
# fibers of 4 segments, periodic in x and z, walls in y, contacts and
# friction): periodic seeding, no wall crossing, segments and length
# conserved, psi(phi) wider than the exact Jeffery orbits of the same
# initial orientations beyond the sampling error (check.py derives it);
# and a pair in contact only through the diagonal image of the two cyclic
# pairs (diagonal.py).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
tutorial="$testDir/../../../tutorials/shearCell"
rm -rf "$runDir" && mkdir -p "$runDir"
cd "$runDir" || fail "no run directory"
"$PYTHON" "$tutorial/shearCell.py" cell --fraction 0.16 --scale 0.5 \
    --nSegments 4 --strain 5 --gdotDt 0.01 --writeStrain 0.5 \
    --orientationStrain 0.1 > log.shearCell || fail "shearCell.py"
cd cell || fail "no case"
runStep blockMesh
runStep fiberSeed
runStep fiberFoam
# A periodic axis that is no cyclic pair of the mesh stops with a message
sed 's/periodic (x z)/periodic (x y)/' system/fiberSeedDict > system/fiberSeedDict.bad
if fiberSeed -dict system/fiberSeedDict.bad > log.fiberSeed.bad 2>&1
then
    fail "fiberSeed accepted periodic (x y) where y has walls"
fi
grep -q "axis 1 of the box .* is not a translational cyclic pair" log.fiberSeed.bad \
    || fail "no FatalIOError naming the periodic axis (log.fiberSeed.bad)"
# The sliding walls: the log names each wall velocity; a velocity along a
# wall's normal stops with a FatalIOError naming the patch
grep -q "patch top slides at (0.0019375 0 0)" log.fiberFoam \
    || fail "the top wall's velocity (gdot Ly/2 along x) is not in the log"
cp -r . ../badVelocity && (
    cd ../badVelocity || exit 1
    rm -rf [1-9]* 0.[0-9]*
    sed -i 's/top (\([^ ]*\) 0 0)/top (\1 1e-3 0)/' constant/fiberCloudProperties
    if fiberFoam > log.fiberFoam.bad 2>&1
    then
        fail "fiberFoam accepted a wall velocity along the wall's normal"
    fi
    grep -q "of wall patch top has a component" log.fiberFoam.bad \
        || fail "no FatalIOError naming the wall patch (badVelocity/log.fiberFoam.bad)"
) || fail "badVelocity"
cd "$runDir" || fail "no run directory"
"$PYTHON" "$testDir/diagonal.py" write diagonal "$testDir/../fiberCases" \
    || fail "diagonal.py write"
(
    cd diagonal || exit 1
    runStep blockMesh
    runStep fiberSeed
    runStep fiberFoam
) || fail "diagonal case"
"$PYTHON" "$testDir/diagonal.py" check diagonal "$testDir/../fiberCases" \
    || fail "diagonal.py check"
"$PYTHON" "$tutorial/shearCellPost.py" cell --window 3 5 --noPlots \
    > log.shearCellPost 2>&1 || { cat log.shearCellPost; fail "shearCellPost.py"; }
"$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py"
echo "shearCell: passed"
