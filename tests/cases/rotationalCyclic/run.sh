#!/bin/bash
# Rigid fibers carried through a rotational cyclic pair: a 90 degree sector
# of the annulus r in [1, 2] mm (side0 <-> side90, rotational about z), the
# frozen solid-body rotation U = Omega x r (Omega = 100 rad/s, written at
# the cell centres and wall face centres by setup.py; leastSquares gradient,
# cellCentreGradient interpolation: exact for this linear field), a one- and
# a four-segment rigid fiber turned by Omega t = 5 rad (three crossings).
# check.py asserts the co-rotation (radius, z, angle to the radial direction,
# centre angle Omega t modulo the sector), the chain continuity across the
# pair in the written particle fields, no segment lost or parked.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh postProcess fiberSeed fiberFoam
freshCase "$testDir"

(
    cd sector || exit 1
    "$PYTHON" ../setup.py mesh . || fail "setup.py mesh"
    runStep blockMesh
    mkdir -p 0
    runStep postProcess -func writeCellCentres -time 0
    "$PYTHON" ../setup.py U . || fail "setup.py U"
) || fail "sector"

(
    cd fibers || exit 1
    cp -r ../sector/constant/polyMesh constant/
    "$PYTHON" ../setup.py fibers > constant/fibers.csv || fail "setup.py fibers"
    runStep fiberSeed
    runStep fiberFoam
    grep -q "periodic transforms" log.fiberFoam || fail "no periodic transforms in the log"
    grep -q "cells, the fiber case's mesh" log.fiberFoam \
        || fail "the fiber case's mesh was not recognised as the flow mesh"
) || fail "fibers"

"$PYTHON" "$testDir/check.py" "$runDir" "$testDir/../fiberCases" || fail "check.py"
echo "rotationalCyclic: passed"
