#!/bin/bash
# Interpolation error in a nonlinear flow: plane Poiseuille u = (1 - y^2,
# 0, 0) written at the cell centres of three meshes (N = 11, 23, 47 cells
# across the channel, N = 3 mod 4 so that the rods' y = +-0.5 always lies a
# quarter cell from a cell centre), two rigid rods (rp 10, one segment) at
# |gdot| = 1, fiberFoam with flowProvider frozen for each interpolation mode
# (cellPoint, cellCentreGradient). check.py compares the Jeffery periods and
# the drift with the exact flow and measures the orders; then a speed
# comparison (200 fibers, 200 steps on the finest mesh), printed only.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary fiberSeed fiberFoam
freshCase "$testDir"

modes="cellPoint cellCentreGradient"
for n in 11 23 47
do
    ch="channel-$n"
    cp -r channel "$ch"
    (
        cd "$ch" || exit 1
        mkdir -p 0
        "$PYTHON" ../setup.py mesh "$n" . || fail "setup.py mesh $n"
        runStep blockMesh
        "$PYTHON" ../setup.py U "$n" . || fail "setup.py U $n"
    ) || fail "$ch"
    for mode in $modes
    do
        dir="fibers-$n-$mode"
        cp -r fibers "$dir"
        (
            cd "$dir" || exit 1
            cp -r "../$ch/constant/polyMesh" constant/
            "$PYTHON" ../setup.py rods > constant/fibers.csv || fail "setup.py rods"
            foamDictionary -entry flowProvider/frozenCoeffs/interpolation -set "$mode" \
                constant/fiberCloudProperties >/dev/null || fail "$dir: interpolation"
            foamDictionary -entry flowProvider/frozenCoeffs/case -set "\"../$ch\"" \
                constant/fiberCloudProperties >/dev/null || fail "$dir: case"
            runStep fiberSeed
            runStep fiberFoam
            grep -q "interpolation $mode" log.fiberFoam || fail "$dir: no 'interpolation $mode' in the log"
        ) || fail "$dir"
    done
done

# Speed: the same fibers, both modes, on the finest mesh
for mode in $modes
do
    dir="bench-$mode"
    cp -r fibers "$dir"
    (
        cd "$dir" || exit 1
        cp -r ../channel-47/constant/polyMesh constant/
        "$PYTHON" ../setup.py bench > constant/fibers.csv || fail "setup.py bench"
        for e in "flowProvider/frozenCoeffs/interpolation $mode" \
                 'flowProvider/frozenCoeffs/case "../channel-47"' \
                 "orientationInterval 0" "logInterval 200"
        do
            foamDictionary -entry "${e%% *}" -set "${e#* }" \
                constant/fiberCloudProperties >/dev/null || fail "$dir: ${e%% *}"
        done
        foamDictionary -entry endTime -set 2 system/controlDict >/dev/null || fail "$dir: endTime"
        foamDictionary -entry writeInterval -set 2 system/controlDict >/dev/null || fail "$dir: writeInterval"
        runStep fiberSeed
        runStep fiberFoam
    ) || fail "$dir"
done

"$PYTHON" "$testDir/check.py" "$runDir" "$FIBERFOAM_DIR/tutorials/jefferyOrbit" || fail "check.py"
echo "poiseuilleInterpolation: passed"
