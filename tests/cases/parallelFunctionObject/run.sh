#!/bin/bash
# The fiberCloud function object inside a parallel pimpleFoam (2 ranks,
# simple (2 1 1), the cut at x = 1 mm) against the same run in serial: the
# badInput suite's closed box (walls at U = (0.02 0 0) m/s, the live
# provider) with the fibersInBox tutorial's three fibers, none of which
# reaches the cut in the 4 steps; the reconstructed cloud at 2 and 4 ms must
# equal the serial one to the flow's round-off. The two pimpleFoam flows are
# not the same to the bit: the linear solvers (tolerance 1e-8, relTol 0 on
# normalised residuals) converge along other paths in parallel (the DILU/DIC
# preconditioners are processor-local), so U differs by up to ~1e-8 |U| and
# Omega by ~1e-8 |U|/h (h = 0.2 mm, |U| 0.02 m/s: scale 100 1/s for w and
# wHist). A fiber's rates follow its samples linearly, its positions are
# 4 steps of them: tolerance 1e-8 of each field's scale (measured: 2e-14
# for v, 4e-12 1/s for w; the fiber arithmetic itself is the serial one,
# tests/cases/parallelJefferyOrbit shows it bit for bit).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary fiberSeed pimpleFoam decomposePar reconstructPar mpirun
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$runDir" && mkdir -p "$runDir"
cd "$runDir" || fail "no run directory"
props=constant/fiberCloudProperties
"$PYTHON" "$testDir/../badInput/setup.py" flow serial --pimple || fail "setup.py flow --pimple"
(
    cd serial || exit 1
    runStep blockMesh
    cp "$FIBERFOAM_DIR/tutorials/fibersInBox/system/fiberSeedDict" system/
    cp "$FIBERFOAM_DIR/tutorials/fibersInBox/constant/fibers.csv" constant/
    cp "$FIBERFOAM_DIR/tutorials/fibersInBox/$props" "$props"
    foamDictionary -entry flowProvider -set "{ model live; liveCoeffs { } }" "$props" \
        >/dev/null || fail "flowProvider live"
    foamDictionary -entry functions -set \
        '{ fibers { type fiberCloud; libs ("libfiberCloud.so"); } }' system/controlDict \
        >/dev/null || fail "function object entry"
    for e in "endTime 0.004" "writeInterval 2" "writePrecision 17"
    do
        # shellcheck disable=SC2086
        foamDictionary -entry ${e% *} -set ${e#* } system/controlDict >/dev/null \
            || fail "controlDict ${e% *}"
    done
    runStep fiberSeed
) || fail "the case"
cp -r serial par
(cd serial && runStep pimpleFoam) || fail "serial pimpleFoam"
(
    cd par || exit 1
    runStep decomposePar
    mpirun --oversubscribe -np 2 pimpleFoam -parallel >log.pimpleFoam 2>&1 \
        || { tail -30 log.pimpleFoam 1>&2; fail "mpirun pimpleFoam -parallel"; }
    grep -q "parallel run on 2 processors" log.pimpleFoam \
        || fail "no parallel start line of the cloud"
    runStep reconstructPar
) || fail "parallel run"
"$PYTHON" "$testDir/../parallelJefferyOrbit/compare.py" --tol 1e-8 --scale w=100 \
    --scale wHist=100 serial par 0.002 0.004 \
    || fail "the parallel function object's cloud differs from serial"
echo "parallelFunctionObject: passed"
