#!/bin/bash
# A decomposed flow case in a parallel run (docs/parallel.md "Stage 2'"):
# the jefferyOrbit Couette flow (frozen) and its four rigid fibers, none of
# which comes near the cut at x = 0 of the simple (2 1 1) decomposition,
# 250 steps on 2 ranks.
# - The flow case decomposed like the fiber case: each processor reads its
#   own processorN part and samples in the segments' own cells (the log
#   says so); the reconstructed cloud at 2.5 s equals the serial one value
#   by value (compare.py: exact, a signed zero allowed) and
#   orientations.dat is byte-identical, with cellPoint and with
#   cellCentreGradient. Why exact: a fiber's samples come from cells and
#   points away from the cut, whose values, gradients and point weights
#   are summed over the same faces and cells in the same order on the
#   processor's part as on the whole mesh.
# - decomposed false (every processor reads the whole flow case): the
#   fiber cells are mapped by cellProcAddressing (the log says so), the
#   same cloud.
# - Stops (FOAM FATAL IO ERROR naming the processor and keyword case): the
#   flow case decomposed (1 2 1) (other counts per processor), into 3
#   parts, or (2 1 1) on a mesh shifted by 1 mm (the same counts, other
#   cells); time latestTime on parts that hold time 0 only while the
#   undecomposed case holds 100 (decomposePar without -latestTime); a
#   fiber on both processors with the decomposed flow case; timeSeries on
#   a decomposed flow case (not built).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh simpleFoam foamDictionary fiberSeed fiberFoam decomposePar \
    reconstructPar transformPoints mpirun
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
freshCase "$FIBERFOAM_DIR/tutorials/jefferyOrbit"
compare="$testDir/../parallelJefferyOrbit/compare.py"

# mpirun on 2 ranks, its output in log.<name>; returns mpirun's status
par()  # <log name> <command...>
{
    local log="log.$1"
    shift
    mpirun --oversubscribe -np 2 "$@" -parallel >"$log" 2>&1
}

# A decomposeParDict: simple with n (<nx> <ny> 1) into <n> parts
decomposeDict()  # <case> <n> <nx> <ny>
{
    cat > "$1/system/decomposeParDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $2;
method          simple;
coeffs          { n ($3 $4 1); }
DICT
}

# Set a keyword of frozenCoeffs (or the model) of a case's fiberCloudProperties
setFlow()  # <case> <entry> <value>
{
    foamDictionary -entry "flowProvider/$2" -set "$3" \
        "$1/constant/fiberCloudProperties" >/dev/null || fail "set flowProvider/$2 in $1"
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
    foamDictionary -entry endTime -set 2.5 system/controlDict >/dev/null || fail "endTime"
    foamDictionary -entry logInterval -set 250 constant/fiberCloudProperties >/dev/null \
        || fail "logInterval"
    foamDictionary -entry writeInterval -set 2.5 system/controlDict >/dev/null \
        || fail "writeInterval"
    foamDictionary -entry writePrecision -set 17 system/controlDict >/dev/null \
        || fail "writePrecision"
) || fail "the fiber case"
decomposeDict fibers 2 2 1

# Flow cases decomposed otherwise, made before couette has processor dirs
cp -r couette couette121
decomposeDict couette121 2 1 2
cp -r couette couette3
decomposeDict couette3 3 3 1
cp -r couette couetteShifted
decomposeDict couetteShifted 2 2 1
(cd couetteShifted && runStep transformPoints -translate '(0.001 0 0)') \
    || fail "transformPoints"
for c in couette121 couette3 couetteShifted
do
    (cd "$c" && runStep decomposePar -latestTime) || fail "decomposePar of $c"
done
# decomposePar without -latestTime: the parts hold time 0 only
cp -r couette couetteTime0
decomposeDict couetteTime0 2 2 1
(cd couetteTime0 && runStep decomposePar) || fail "decomposePar of couetteTime0"
# The flow case decomposed like the fiber case
decomposeDict couette 2 2 1
(cd couette && runStep decomposePar -latestTime) || fail "decomposePar of couette"

for interp in cellPoint cellCentreGradient
do
    cp -r fibers "serial_$interp"
    setFlow "serial_$interp" frozenCoeffs/interpolation "$interp"
    (cd "serial_$interp" && runStep fiberFoam) || fail "serial run ($interp)"
    cp -r "serial_$interp" "par_$interp"
    (
        cd "par_$interp" || exit 1
        rm -rf 2.5 postProcessing log.*
        runStep decomposePar
        par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "mpirun fiberFoam -parallel"; }
        grep -q "each processor reads its processorN part, decomposed like the fiber case" \
            log.fiberFoam || { grep -A3 "flow mesh" log.fiberFoam 1>&2; fail "no log line of the decomposed path"; }
        grep -q "flow mesh 440 cells" log.fiberFoam || fail "the flow mesh is not the 440 cells of both parts"
        runStep reconstructPar
    ) || fail "parallel run on the decomposed flow case ($interp)"
    "$PYTHON" "$compare" "serial_$interp" "par_$interp" 2.5 \
        || fail "parallel cloud on the decomposed flow case differs from serial ($interp)"
    cmp "serial_$interp/postProcessing/fiberCloud/0/orientations.dat" \
        "par_$interp/postProcessing/fiberCloud/0/orientations.dat" \
        || fail "orientations.dat on the decomposed flow case differs from serial ($interp)"
done

# The whole flow case on every processor: cells mapped by cellProcAddressing
cp -r par_cellCentreGradient whole
(
    cd whole || exit 1
    rm -rf processor*/2.5 2.5 postProcessing log.fiberFoam log.reconstructPar
    setFlow . frozenCoeffs/decomposed false
    par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "mpirun fiberFoam -parallel (whole)"; }
    grep -q "every processor reads the whole flow case, the fiber case's cells mapped onto it by cellProcAddressing" \
        log.fiberFoam || { grep -A3 "flow mesh" log.fiberFoam 1>&2; fail "no log line of the mapped whole path"; }
    runStep reconstructPar
) || fail "parallel run on the whole flow case"
"$PYTHON" "$compare" serial_cellCentreGradient whole 2.5 \
    || fail "parallel cloud on the whole flow case differs from serial"

# A run that must stop before its time loop with a message (a grep -E pattern)
mustStop()  # <case> <what> <pattern>
{
    (
        cd "$1" || exit 1
        if par fiberFoam fiberFoam
        then
            fail "fiberFoam -parallel ran with $2"
        fi
        grep -q "FOAM FATAL IO ERROR" log.fiberFoam || { cat log.fiberFoam 1>&2; fail "no FatalIOError for $2"; }
        grep -Eq "$3" log.fiberFoam || { cat log.fiberFoam 1>&2; fail "no message for $2: $3"; }
        grep -q "Starting time loop" log.fiberFoam && fail "the time loop started with $2"
        true
    ) || exit 1
}

# Flow cases decomposed otherwise
for c in couette121 couette3 couetteShifted couetteTime0
do
    cp -r par_cellPoint "stop_$c"
    rm -rf "stop_$c"/2.5 "stop_$c"/processor*/2.5
    setFlow "stop_$c" frozenCoeffs/case "\"../$c\""
done
mustStop stop_couette121 "the flow case decomposed (1 2 1)" \
    "processor0: [0-9]+ points \(fiber case [0-9]+\), [0-9]+ cells \(fiber case 220\)"
grep -q "keyword case" stop_couette121/log.fiberFoam || fail "the message does not name keyword case"
mustStop stop_couette3 "the flow case in 3 parts" \
    "Parallel run on 2 processors: the flow case .*couette3.? \(keyword case\) is decomposed into 3 parts"
mustStop stop_couetteShifted "the flow case on a shifted mesh" \
    "the cells of processor0 processor1 are not the fiber case's cells"
mustStop stop_couetteTime0 "parts older than the undecomposed flow case" \
    "its parts' latest time is 0, its undecomposed case has the later time 100"

# A fiber on both processors (the fifth, at y = 0.25 m, x -0.05..0.15 m)
cp -r fibers cut
(
    cd cut || exit 1
    "$PYTHON" ../makeFibers.py --translating > constant/fibers.csv || exit 1
    runStep fiberSeed
    runStep decomposePar
) || fail "the case with a cut fiber"
mustStop cut "a fiber on both processors" \
    "decomposed flow case .*couette.? \(keyword case\): 1 fibers have segments on more than one processor"
grep -q "fiber 4 on processors 0 and 1" cut/log.fiberFoam || fail "the message does not name fiber 4"

# timeSeries on the decomposed flow case: not built
cp -r stop_couette3 timeSeries
setFlow timeSeries model timeSeries
foamDictionary -entry flowProvider/timeSeriesCoeffs -set '{ case "../couette"; }' \
    timeSeries/constant/fiberCloudProperties >/dev/null || fail "timeSeriesCoeffs"
mustStop timeSeries "timeSeries on a decomposed flow case" \
    "reading a decomposed time series is not built"
# A fiber carried onto the cut during the run, on a 3-D mesh (the persistent
# path, where fibers may cross processors with the whole flow case): the
# parallelStraddle frozen shear (u = (y, 0, 0) at the cell centres) with
# its fiber 1 only (L 0.6 along x from x = -1.2 at y = 0.4, 0.4 m/s), the
# flow case decomposed like the fiber case. Its samples reach processor 1's
# cells at about 1.5 s: cellPoint locates each sample point (outside the
# part), cellCentreGradient checks each segment's centre in its cell (a
# centre held by processor 1 is outside the part); both stop with stage
# 1's message for samples outside a processor's flow mesh.
"$PYTHON" "$testDir/../parallelStraddle/setup.py" carried/case "$testDir/../fiberCases" frozen \
    || fail "setup.py (carried)"
(
    cd carried/flow || exit 1
    runStep blockMesh
    cp ../case/system/decomposeParDict system/ || exit 1
    runStep decomposePar -latestTime
) || fail "the decomposed frozen shear (carried/flow)"
(
    cd carried/case || exit 1
    awk -F, 'NR == 1 || $1 == 1' constant/fibers.csv > fibers1.csv || exit 1
    mv fibers1.csv constant/fibers.csv || exit 1
    runStep blockMesh
    runStep fiberSeed
    runStep decomposePar
) || fail "the carried fiber case"
for interp in cellPoint cellCentreGradient
do
    cp -r carried/case "carried/$interp"
    setFlow "carried/$interp" frozenCoeffs/interpolation "$interp"
    (
        cd "carried/$interp" || exit 1
        if par fiberFoam fiberFoam
        then
            fail "fiberFoam -parallel ran on with a fiber carried onto the cut ($interp)"
        fi
        grep -q "each processor reads its processorN part" log.fiberFoam \
            || { cat log.fiberFoam 1>&2; fail "the carried run did not read the parts ($interp)"; }
        grep -Eq "Fiber 1, step from time 1\.[3-6][0-9]*: [0-9]+ flow samples lie outside the flow mesh of processor 0" \
            log.fiberFoam || { tail -40 log.fiberFoam 1>&2; fail "no message for the fiber carried onto the cut ($interp)"; }
    ) || exit 1
done
echo "parallelFlowCase: passed"
