#!/bin/bash
# fiberFoam -parallel stops at once with an explicit message (parallel runs
# are not supported yet), exit status non-zero, before reading the case.
# So does a mesh with a rotational cyclic pair (a 90 degree sector): the
# chains are unwrapped by translations only.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/../outlet/setup.py" "$runDir" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir" || fail "no case"
runStep blockMesh
runStep fiberSeed
if fiberFoam -parallel >log.fiberFoam 2>&1
then
    fail "fiberFoam -parallel exited with status 0"
fi
grep -q "parallel runs are not supported yet" log.fiberFoam \
    || { cat log.fiberFoam 1>&2; fail "no explicit message from fiberFoam -parallel"; }
grep -q "Starting time loop" log.fiberFoam && fail "fiberFoam -parallel started the time loop"

freshCase "$FIBERFOAM_DIR/tutorials/fibersInBox"
cp "$testDir/sector/blockMeshDict" system/
cp "$testDir/sector/fibers.csv" constant/
runStep -s sector blockMesh
runStep -s sector fiberSeed
if fiberFoam >log.fiberFoam.sector 2>&1
then
    fail "fiberFoam ran on a mesh with a rotational cyclic"
fi
grep -q "patch side0 of type cyclic (rotational) is not supported" log.fiberFoam.sector \
    || { cat log.fiberFoam.sector 1>&2; fail "no explicit message for the rotational cyclic"; }
echo "parallelMessage: passed"
