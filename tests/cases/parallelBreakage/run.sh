#!/bin/bash
# Breakage in parallel (2 ranks): two buckling fibers, one per processor,
# breaking in the same steps; against the serial run: globally unique ids
# (globalIndex offsets), total length exact, the same segments to the bit and
# the same cuts in breakage.csv (setup.py, check.py). Twice: decomposed
# between the fibers (2 1 1), and across both (1 2 1).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam decomposePar reconstructPar mpirun foamDictionary
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/setup.py" "$runDir/par" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir/par" || fail "no case"
runStep blockMesh
runStep fiberSeed
cp -r . ../serial
(cd ../serial && runStep fiberFoam) || fail "serial run"
cp -r . ../across
runStep decomposePar
mpirun --oversubscribe -np 2 fiberFoam -parallel >log.fiberFoam 2>&1 \
    || { tail -30 log.fiberFoam 1>&2; fail "mpirun fiberFoam -parallel"; }
grep -q "broken hinges 6" log.fiberFoam || fail "no progress line with 6 broken hinges"
runStep reconstructPar
"$PYTHON" "$testDir/check.py" "$runDir/serial" "$runDir/par" "$testDir/../fiberCases" \
    || fail "check.py"

# Across the boundary: simple (1 2 1) cuts both fibers at y = 0 (their
# middle hinge): each is solved by the processor of its segment 0 and breaks
# there; the pieces' particles go to the processors that hold them
cd "$runDir/across" || fail "no case"
foamDictionary -entry coeffs/n -set "(1 2 1)" system/decomposeParDict >/dev/null \
    || fail "decomposeParDict"
runStep decomposePar
mpirun --oversubscribe -np 2 fiberFoam -parallel >log.fiberFoam 2>&1 \
    || { tail -30 log.fiberFoam 1>&2; fail "mpirun fiberFoam -parallel (across)"; }
grep -q "2 fibers across processors" log.fiberFoam || fail "the fibers are not across processors"
grep -q "broken hinges 6" log.fiberFoam || fail "no progress line with 6 broken hinges (across)"
runStep reconstructPar
"$PYTHON" "$testDir/check.py" "$runDir/serial" "$runDir/across" "$testDir/../fiberCases" \
    || fail "check.py (across)"
echo "parallelBreakage: passed"
