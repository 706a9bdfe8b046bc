#!/bin/bash
# fiberFoam -parallel on 2 ranks against the serial run (docs/parallel.md).
# The jefferyOrbit tutorial's Couette flow (frozen, cellPoint, the flow case
# read whole by every processor) and its four rigid fibers, none of which
# reaches the cut at x = 0 of the simple (2 1 1) decomposition, 500 steps:
# - the reconstructed cloud at 2.5 s and 5 s equals the serial one value by
#   value (compare.py: exact, a signed zero allowed) and orientations.dat
#   is byte-identical (each fiber's arithmetic is the serial one: it is
#   solved on one processor from the same particles and flow samples);
# - a restart of the parallel run from 2.5 s gives the same cloud at 5 s;
# - this case is 2-D (one cell thick), so the particle path: there a fiber
#   cut by the decomposition stops at the start, naming the fiber and both
#   processors, and a fiber carried (0.25 m/s) onto the cut stops when its
#   front segment reaches the processor face, naming fiber, segment, patch
#   and processors (fibers across processors run on the persistent path of
#   a 3-D mesh: tests/cases/parallelStraddle).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh simpleFoam foamDictionary fiberSeed fiberFoam decomposePar \
    reconstructPar mpirun
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
freshCase "$FIBERFOAM_DIR/tutorials/jefferyOrbit"
compare="$testDir/compare.py"

# mpirun on 2 ranks, its output in log.<name>; returns mpirun's status
par()  # <log name> <command...>
{
    local log="log.$1"
    shift
    mpirun --oversubscribe -np 2 "$@" -parallel >"$log" 2>&1
}

(
    cd couette || exit 1
    cp -r 0.orig 0
    runStep blockMesh
    runStep simpleFoam
) || fail "the Couette flow (couette/)"

(
    cd fibers || exit 1
    cp -r ../couette/constant/polyMesh constant/
    "$PYTHON" ../makeFibers.py > constant/fibers.csv || fail "makeFibers.py"
    runStep fiberSeed
    foamDictionary -entry endTime -set 5 system/controlDict >/dev/null || fail "endTime"
    foamDictionary -entry logInterval -set 250 constant/fiberCloudProperties >/dev/null \
        || fail "logInterval"
    foamDictionary -entry writeInterval -set 2.5 system/controlDict >/dev/null \
        || fail "writeInterval"
    # 17 digits: the ASCII fields read back to the bit (an exact restart)
    foamDictionary -entry writePrecision -set 17 system/controlDict >/dev/null \
        || fail "writePrecision"
    cat > system/decomposeParDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
DICT
) || fail "the fiber case"

cp -r fibers serial
(cd serial && runStep fiberFoam) || fail "serial run"

cp -r fibers par
(
    cd par || exit 1
    runStep decomposePar
    par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "mpirun fiberFoam -parallel"; }
    grep -q "parallel run on 2 processors, segments per processor 2{8}" log.fiberFoam \
        || fail "no parallel start line with 8 segments on each processor"
    grep -q "fibers 4, segments 16" log.fiberFoam \
        || fail "the progress line does not count the fibers of both processors"
    runStep reconstructPar
) || fail "parallel run"
"$PYTHON" "$compare" serial par 2.5 5 || fail "parallel cloud differs from serial"
cmp serial/postProcessing/fiberCloud/0/orientations.dat par/postProcessing/fiberCloud/0/orientations.dat \
    || fail "orientations.dat of the parallel run differs from serial"

# Restart of the parallel run from 2.5 s
cp -r par restart
(
    cd restart || exit 1
    rm -rf processor*/5 2.5 5 postProcessing
    foamDictionary -entry startFrom -set latestTime system/controlDict >/dev/null || exit 1
    par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "parallel restart"; }
    grep -q "restart state from" log.fiberFoam || fail "the restart read no state"
    runStep reconstructPar -time 5
) || fail "parallel restart"
"$PYTHON" "$compare" serial restart 5 || fail "parallel restart differs from serial"

# A fiber cut by the decomposition (the fifth, at y = 0.25 m, x -0.05..0.15 m)
cp -r fibers cut
(
    cd cut || exit 1
    "$PYTHON" ../makeFibers.py --translating > constant/fibers.csv || exit 1
    runStep fiberSeed
    runStep decomposePar
    if par fiberFoam fiberFoam
    then
        fail "fiberFoam -parallel ran with a fiber on both processors"
    fi
    grep -q "fiber 4 on processors 0 and 1" log.fiberFoam \
        || { cat log.fiberFoam 1>&2; fail "no message naming fiber 4 and processors 0 and 1"; }
    grep -q "Starting time loop" log.fiberFoam && fail "the time loop started"
    true
) || fail "fiber cut by the decomposition"

# A fiber carried onto the cut: L 0.2 m at y = 0.25 m from x = -0.4 m; its
# front segment's centre (segment 3, x -0.225 m) reaches x = 0 after 0.9 s
cp -r fibers crossing
(
    cd crossing || exit 1
    {
        echo "fiberId,x,y,z"
        for x in -0.4 -0.35 -0.3 -0.25 -0.2; do echo "0,$x,0.25,0"; done
    } > constant/fibers.csv
    runStep fiberSeed
    runStep decomposePar
    if par fiberFoam fiberFoam
    then
        fail "fiberFoam -parallel ran on with a fiber entering the other processor"
    fi
    grep -q "Fiber 0, segment 3: in the step to time 0\.9[0-9]* its centre .* moves from processor 0 across the processor patch procBoundary0to1 into processor 1" \
        log.fiberFoam || { cat log.fiberFoam 1>&2; fail "no message naming fiber, segment, patch and processors"; }
) || fail "fiber carried onto the cut"
echo "parallelJefferyOrbit: passed"
