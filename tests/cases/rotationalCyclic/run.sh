#!/bin/bash
# Rigid fibers carried through a rotational cyclic pair: a 90 degree sector
# of the annulus r in [1, 2] mm (side0 <-> side90, rotational about z), the
# frozen solid-body rotation U = Omega x r (Omega = 100 rad/s, written at
# the cell centres and wall face centres by setup.py; leastSquares gradient,
# cellCentreGradient interpolation: exact for this linear field), a one- and
# a four-segment rigid fiber turned by Omega t = 5 rad (three crossings).
# check.py asserts the co-rotation (radius, z, angle to the radial direction,
# centre angle Omega t modulo the sector), the chain continuity across the
# pair in the written particle fields, no segment lost or parked. The same
# with cellPoint interpolation (not exact for this field: structural checks
# only, the accuracy printed).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh postProcess foamDictionary fiberSeed fiberFoam
freshCase "$testDir"

(
    cd sector || exit 1
    "$PYTHON" ../setup.py mesh . || fail "setup.py mesh"
    runStep blockMesh
    mkdir -p 0
    runStep postProcess -func writeCellCentres -time 0
    "$PYTHON" ../setup.py U . || fail "setup.py U"
) || fail "sector"

for mode in cellCentreGradient cellPoint
do
    dir="fibers-$mode"
    cp -r fibers "$dir"
    (
        cd "$dir" || exit 1
        cp -r ../sector/constant/polyMesh constant/
        foamDictionary -entry flowProvider/frozenCoeffs/interpolation -set "$mode" \
            constant/fiberCloudProperties >/dev/null || fail "$dir: interpolation"
        "$PYTHON" ../setup.py fibers > constant/fibers.csv || fail "setup.py fibers"
        runStep fiberSeed
        runStep fiberFoam
        grep -q "periodic transforms" log.fiberFoam || fail "$dir: no periodic transforms in the log"
        grep -q "cells, the fiber case's mesh" log.fiberFoam \
            || fail "$dir: the fiber case's mesh was not recognised as the flow mesh"
    ) || fail "$dir"
done

"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" fibers-cellCentreGradient \
    || fail "check.py (cellCentreGradient)"
"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" fibers-cellPoint structural \
    || fail "check.py (cellPoint)"
echo "rotationalCyclic: passed"
