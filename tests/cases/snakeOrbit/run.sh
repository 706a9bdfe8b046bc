#!/bin/bash
# Buckling on the compression axis of planar extension (issue 10, section 3):
# the snakeOrbit tutorial's four test runs (./Allrun -test): one fiber (rp 40,
# 16 segments, E 1e9 Pa, 1000 Pa s) on the compression axis with a 1e-6 rad
# half-sine bow, for beadChain and slenderBody at 0.5 and 2 x the onset that
# the tutorial's independent linear analysis (stability.py) predicts for the
# model. check.py fits the growth rate of the largest hinge angle and checks
# it against the analysis with derived tolerances (see its docstring).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
freshCase "$_projectDir/tutorials/snakeOrbit"
./Allclean >/dev/null 2>&1
./Allrun -test >log.Allrun 2>&1 \
    || { tail -30 log.Allrun 1>&2; fail "the tutorial's Allrun -test failed (log: $runDir/log.Allrun)"; }
"$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py (case: $runDir)"
echo "snakeOrbit: passed"
