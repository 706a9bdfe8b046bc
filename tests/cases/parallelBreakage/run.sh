#!/bin/bash
# Breakage in parallel (2 ranks): two buckling fibers, one per processor,
# breaking in the same steps; against the serial run: globally unique ids
# (globalIndex offsets), total length exact, the same segments to the bit and
# the same cuts in breakage.csv (setup.py, check.py).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam decomposePar reconstructPar mpirun
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/setup.py" "$runDir/par" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir/par" || fail "no case"
runStep blockMesh
runStep fiberSeed
cp -r . ../serial
(cd ../serial && runStep fiberFoam) || fail "serial run"
runStep decomposePar
mpirun --oversubscribe -np 2 fiberFoam -parallel >log.fiberFoam 2>&1 \
    || { tail -30 log.fiberFoam 1>&2; fail "mpirun fiberFoam -parallel"; }
grep -q "broken hinges 6" log.fiberFoam || fail "no progress line with 6 broken hinges"
runStep reconstructPar
"$PYTHON" "$testDir/check.py" "$runDir/serial" "$runDir/par" "$testDir/../fiberCases" \
    || fail "check.py"
echo "parallelBreakage: passed"
