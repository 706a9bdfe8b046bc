#!/bin/bash
# flowProvider timeSeries: a hand-made "finished transient run" on the
# poiseuilleInterpolation channel mesh (N 11) with a spatially uniform U
# written at t = 0, 1, 2.5, 4 (u_x = 0.2, 0.5, 0.1, 0.3: piecewise linear in
# time, two kinks), and one rigid rod moved with the Euler integrator for
# both interpolation modes. A rigid rod in a uniform flow moves with it, so
# its centre after n steps is x_0 + dt sum_m u(t_m): check.py compares it
# with the linear interpolation between the bracketing written times.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary fiberSeed fiberFoam
src="$testDir/../poiseuilleInterpolation"
freshCase "$src"
cp "$testDir/writeTimes.py" .

cp -r channel transient
(
    cd transient || exit 1
    "$PYTHON" ../setup.py mesh 11 . || fail "setup.py mesh"
    runStep blockMesh
    "$PYTHON" ../writeTimes.py . || fail "writeTimes.py"
) || fail "transient"

for mode in cellPoint cellCentreGradient
do
    dir="fibers-$mode"
    cp -r fibers "$dir"
    (
        cd "$dir" || exit 1
        cp -r ../transient/constant/polyMesh constant/
        "$PYTHON" ../setup.py rods > constant/fibers.csv || fail "setup.py rods"
        p=constant/fiberCloudProperties
        foamDictionary -entry flowProvider/model -set timeSeries $p >/dev/null || fail "model"
        foamDictionary -entry flowProvider/frozenCoeffs -remove $p >/dev/null || fail "remove"
        foamDictionary -entry flowProvider/timeSeriesCoeffs -set \
            "{ case \"../transient\"; interpolation $mode; }" $p >/dev/null || fail "coeffs"
        foamDictionary -entry integrator/model -set euler $p >/dev/null || fail "integrator"
        foamDictionary -entry orientationInterval -set 1 $p >/dev/null || fail "interval"
        foamDictionary -entry endTime -set 4 system/controlDict >/dev/null || fail "endTime"
        foamDictionary -entry writeInterval -set 4 system/controlDict >/dev/null || fail "writeInterval"
        runStep fiberSeed
        runStep fiberFoam
        grep -q "4 times 0 .. 4" log.fiberFoam || fail "$dir: timeSeries did not list the 4 times"
        # Single phase: no gas-phase count (the rod at y = 0.5 sits where
        # interFoamMixture's air is)
        if grep -q "gas phase" log.fiberFoam; then fail "$dir: a single-phase run reported fibers in a gas phase"; fi
    ) || fail "$dir"
done

# Errors that must stop at read or step time, naming the keyword
cp -r fibers-cellPoint errors
(
    cd errors || exit 1
    p=constant/fiberCloudProperties
    cp $p $p.good
    foamDictionary -entry flowProvider/timeSeriesCoeffs/interpolation -set cellCentre $p >/dev/null \
        || fail "set a bad interpolation"
    if fiberFoam > log.badInterpolation 2>&1; then fail "fiberFoam ran with interpolation cellCentre"; fi
    grep -q "FOAM FATAL IO ERROR" log.badInterpolation && grep -q "cellCentreGradient" log.badInterpolation \
        && grep -q "interpolation" log.badInterpolation \
        || { tail -20 log.badInterpolation; fail "bad interpolation: no FatalIOError listing the models"; }
    cp $p.good $p
    foamDictionary -entry endTime -set 4.5 system/controlDict >/dev/null || fail "endTime 4.5"
    if fiberFoam > log.pastEnd 2>&1; then fail "fiberFoam ran past the flow's last time"; fi
    grep -q "outside the written times 0 .. 4" log.pastEnd \
        || { tail -20 log.pastEnd; fail "past the last time: no message naming the written times"; }
) || fail "error checks"

cp "$testDir/writeTimes.py" . && "$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py"
echo "timeSeries: passed"
