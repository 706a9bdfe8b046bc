#!/bin/bash
# Bad input: one mistake per run, each in a fresh copy of a small good case.
# Every run must stop (non-zero exit) with a FOAM FATAL (IO) ERROR whose
# text names the file, keyword or fiber and gives a hint (the patterns of
# the table), and must write nothing: no new or changed file and no new
# directory in the case (logs aside).
#
# Base cases, set up once:
#   flow/    a hand-made flow result (setup.py: blockMesh box 2 x 1 x 1 mm,
#            10 x 5 x 5 cells, uniform U (0.02 0 0), Newtonian) at time 0,
#   flow2/   the same written at times 0 and 0.01 (timeSeries),
#   fibers/  tutorials/fibersInBox (its own 20 x 10 x 10 mesh, 3 fibers,
#            8 segments, seeded by fiberSeed) with flowProvider frozen on
#            ../flow, endTime 0.002 (2 steps, no write before step 5),
#   fo/      a pimpleFoam case (setup.py --pimple) with the fibers seeded
#            and the fiberCloud function object, flowProvider live.
# The good runs (fiberFoam frozen and timeSeries, pimpleFoam with the
# function object) pass first.
#
# Adding a case is one line of the table at the end:
#   bad  <name> [-b fo] '<edit>' '<pattern>'...   (the run must stop)
#   warn <name> [-b fo] '<edit>' '<pattern>'...   (exit 0 with a warning)
# <edit> is run by eval in the copy of the base (fibers/, or fo/ with -b
# fo) before the run; it may set run="<command>" (default fiberFoam). The
# patterns are grep -E patterns that must all be in the run's output.
# Helpers for edits: fcp/fcpRm (constant/fiberCloudProperties entry set or
# removed), ctl (system/controlDict), frozen/timeSeries <case> (select the
# provider on a flow case), flowCase <dir> [setup.py flow options] (a new
# flow case inside the copy, meshed). BADINPUT_ONLY=<regex> runs the
# matching cases only.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary fiberSeed fiberFoam pimpleFoam decomposePar mpirun
start=$SECONDS
rm -rf "$runDir" && mkdir -p "$runDir"
cd "$runDir" || fail "cannot enter $runDir"
setup="$testDir/setup.py"

# ---- helpers for the edits ---------------------------------------------------
props=constant/fiberCloudProperties
fcp()   { foamDictionary -entry "$1" -set "$2" "$props" >/dev/null || fail "fcp $*"; }
fcpRm() { foamDictionary -entry "$1" -remove "$props" >/dev/null || fail "fcpRm $*"; }
ctl()   { foamDictionary -entry "$1" -set "$2" system/controlDict >/dev/null || fail "ctl $*"; }
flowCase()  # <dir> [setup.py flow options]
{
    "$PYTHON" "$setup" flow "$@" || fail "setup.py flow $*"
    (cd "$1" && blockMesh >log.blockMesh 2>&1) || fail "blockMesh in $1"
}
frozen()      { fcp flowProvider "{ model frozen; frozenCoeffs { case \"$1\"; time latestTime; } }"; }
timeSeries()  { fcp flowProvider "{ model timeSeries; timeSeriesCoeffs { case \"$1\"; } }"; }
contactOn()   { fcp contact "{ model excludedVolume; excludedVolumeCoeffs { nu 1e-3; shearRateRef 1; } }"; }
wallWith()    { contactOn; fcp wall "$1"; }
analytic()    { fcp flowProvider "{ model analytic; analyticCoeffs { $1 } }"; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# ---- base cases ----------------------------------------------------------------
flowCase flow
flowCase flow2 --times 0 0.01

freshBase="$runDir/fibers"
mkdir -p "$freshBase" && cp -r "$FIBERFOAM_DIR/tutorials/fibersInBox"/. "$freshBase"/
(
    cd "$freshBase" || exit 1
    runStep blockMesh
    runStep fiberSeed
    frozen ../flow
    ctl endTime 0.002
) || fail "the fiber base case"

"$PYTHON" "$setup" flow fo --pimple || fail "setup.py flow fo --pimple"
(
    cd fo || exit 1
    runStep blockMesh
    cp "$FIBERFOAM_DIR/tutorials/fibersInBox/system/fiberSeedDict" system/
    cp "$FIBERFOAM_DIR/tutorials/fibersInBox/constant/fibers.csv" constant/
    cp "$freshBase/$props" "$props"
    fcp flowProvider "{ model live; liveCoeffs { } }"
    foamDictionary -entry functions -set \
        '{ fibers { type fiberCloud; libs ("libfiberCloud.so"); } }' system/controlDict \
        >/dev/null || fail "function object entry"
    runStep fiberSeed
) || fail "the function object base case"

# The good runs
goodRun()  # <name> <base> <edit> <command>
{
    rm -rf "good.$1" && cp -r "$2" "good.$1"
    (
        cd "good.$1" || exit 1
        eval "$3"
        runStep $4
    ) || fail "good run $1"
    echo "ok: good run $1"
}
goodRun frozen "$freshBase" ":" fiberFoam
goodRun timeSeries "$freshBase" "timeSeries ../flow2" fiberFoam
goodRun functionObject fo ":" pimpleFoam

# ---- the runner ------------------------------------------------------------------
nBad=0
nWarn=0
failed=()

# Files and directories of the case, logs aside
listCase()
{
    find . \( -name 'log.*' -o -name '.marker' \) -prune -o -print | LC_ALL=C sort
}

runCase()  # warn|bad <name> [-b base] <edit> <pattern>...
{
    local mode="$1" name="$2"
    shift 2
    local base="$freshBase"
    if [ "$1" = "-b" ]
    then
        base="$runDir/$2"
        shift 2
    fi
    local edit="$1"
    shift
    if [ -n "$BADINPUT_ONLY" ] && ! [[ "$name" =~ $BADINPUT_ONLY ]]
    then
        return 0
    fi
    local dir="$runDir/$name"
    rm -rf "$dir" && cp -r "$base" "$dir"
    local why
    why="$(
        cd "$dir" || { echo "cannot enter $dir"; exit 1; }
        run=fiberFoam
        eval "$edit" >log.edit 2>&1 || { echo "the edit failed (log.edit)"; exit 1; }
        listCase >log.before
        touch .marker
        sleep 0.01
        $run >log.run 2>&1
        rc=$?
        if [ "$mode" = bad ]
        then
            [ $rc -ne 0 ] || { echo "$run exited with status 0"; exit 1; }
            grep -q "FOAM FATAL" log.run || { echo "exit status $rc without a FOAM FATAL message"; exit 1; }
        else
            [ $rc -eq 0 ] || { echo "$run exited with status $rc"; exit 1; }
            grep -q "FOAM Warning" log.run || { echo "no FOAM Warning"; exit 1; }
        fi
        for p in "$@"
        do
            grep -qE -- "$p" log.run || { echo "'$p' not in the output"; exit 1; }
        done
        if [ "$mode" = bad ]
        then
            listCase >log.after
            diff log.before log.after >log.diff || { echo "the run left new files: $(head -5 log.diff | tr '\n' ' ')"; exit 1; }
            changed="$(find . -newer .marker -type f ! -name 'log.*' | head -5)"
            [ -z "$changed" ] || { echo "the run changed files: $changed"; exit 1; }
        fi
    )" || {
        failed+=("$name")
        echo "FAILED: $name: $why (log: $dir/log.run)"
        tail -15 "$dir/log.run" | sed 's/^/    | /'
        return 0
    }
    if [ "$mode" = bad ]; then nBad=$((nBad + 1)); else nWarn=$((nWarn + 1)); fi
    echo "ok: $name"
}
bad()  { runCase bad "$@"; }
warn() { runCase warn "$@"; }

# ---- the table -------------------------------------------------------------------
# flow fields: non-finite values, missing files
bad  frozenNaNU          'flowCase flowNaN --format binary --nan 0:17; frozen flowNaN' \
     'Field U' 'non-finite' 'cell 17' 'flowNaN/0/U' 'rerun the flow case'
bad  timeSeriesNaNU      'flowCase flowNaN --format binary --times 0 0.01 --nan 0.01:5; timeSeries flowNaN' \
     'Field U' 'non-finite' 'cell 5' 'flowNaN/0.01/U' 'rerun the flow case'
bad  flowUMissing        'cp -r ../flow flowNoU; rm flowNoU/0/U; frozen flowNoU' \
     'no velocity field U' 'keyword U' 'Its files there: none'
bad  flowUNameWrong      'fcp flowProvider/frozenCoeffs/U Uwrong' \
     'no velocity field Uwrong' 'keyword U' 'Its files there: U'
bad  flowCaseMissing     'frozen noSuchCase' \
     'noSuchCase.* does not exist' 'keyword case' 'relative path is taken from the fiber case'
bad  flowCaseNotACase    'mkdir notACase; frozen notACase' \
     'no system/controlDict' 'keyword case' 'not an OpenFOAM case'
bad  flowMeshMissing     'cp -r ../flow flowNoMesh; rm -r flowNoMesh/constant/polyMesh; frozen flowNoMesh' \
     'flowNoMesh.* has no mesh' 'keyword case' 'Mesh it'
bad  flowTransportMissing 'cp -r ../flow flowNoTP; rm flowNoTP/constant/transportProperties; frozen flowNoTP' \
     'has no .*flowNoTP/constant/transportProperties' 'keyword case' 'viscosity is read from it'
bad  flowNoTimes         'cp -r ../flow flowEmpty; rm -r flowEmpty/0; frozen flowEmpty' \
     'has no time directories' 'keyword case' 'run its solver first'

# the flow mesh against the fiber case's
bad  flowMeshDisjoint    'flowCase flowFar --box 0.01 0.012 0 0.001 0 0.001; frozen flowFar' \
     'do not overlap' 'bounding box' 'keyword case' 'Read the flow case the fibers were seeded for'
bad  flowMeshShort       'flowCase flowShort --box 0 0.0007 0 0.001 0 0.001 --cells 7 5 5; frozen flowShort' \
     '5 of the 8 fiber segments' 'outside the flow mesh' 'maxOutsideShare' 'seed them where'
bad  flowMeshLeftInStep  'flowCase flowHalf --box 0 0.001 0 0.001 0 0.001 --cells 5 5 5 --U 0.2 0 0; frozen flowHalf; ctl endTime 0.004' \
     "In the fibers' step to time 0.00[23]" '% of [0-9]+ samples' 'maxOutsideShare' 'covers the fibers'

# frozen / timeSeries keywords
bad  frozenCoeffsMissing 'fcpRm flowProvider/frozenCoeffs' \
     'frozenCoeffs missing' 'needs its coefficients' 'fiberCloudProperties'
bad  flowCaseKeyMissing  'fcpRm flowProvider/frozenCoeffs/case' \
     'Keyword case missing' 'relative to the' 'frozenCoeffs'
bad  flowTimeKeyMissing  'fcpRm flowProvider/frozenCoeffs/time' \
     'Keyword time missing' 'latestTime' 'frozenCoeffs'
bad  flowTimeNotWritten  'fcp flowProvider/frozenCoeffs/time 7' \
     'Time 7 \(keyword time\) is not a time' 'Its times'
bad  flowTimeWrongType   'fcp flowProvider/frozenCoeffs/time "\"last\""' \
     'expected latestTime or a time value' "The flow case's times"
bad  flowCaseWrongType   'fcp flowProvider/frozenCoeffs/case 5' \
     'frozenCoeffs.case at line' 'expected string'
bad  maxOutsideShareZero 'fcp flowProvider/frozenCoeffs/maxOutsideShare 0' \
     'Keyword maxOutsideShare' 'is 0' 'must be in \(0, 1\]'
bad  maxOutsideShareBad  'fcp flowProvider/frozenCoeffs/maxOutsideShare 1.5' \
     'Keyword maxOutsideShare' 'must be in \(0, 1\]' 'frozenCoeffs'
bad  interpolationUnknown 'fcp flowProvider/frozenCoeffs/interpolation cellPiont' \
     'cellPiont' 'cellCentreGradient' 'interpolation'
bad  timeSeriesEndLate   'timeSeries ../flow2; ctl endTime 0.02' \
     'endTime 0.02' 'outside the written times 0 .. 0.01' 'Set endTime in .*controlDict' 'at most 0.01'
bad  timeSeriesStartEarly 'flowCase flowLate --times 0.001 0.01; timeSeries flowLate' \
     'starts at time 0, before the first written time 0.001' 'Set startTime in .*controlDict'
bad  timeSeriesOneTime   'timeSeries ../flow' \
     'has 1 written times' 'timeSeries needs at least two' 'keyword case'

# flowProvider selection, analytic, live
bad  flowProviderMissing 'fcpRm flowProvider' \
     'Keyword flowProvider missing' 'fiberCloudProperties' 'frozen.*timeSeries'
bad  flowModelMissing    'fcpRm flowProvider/model' \
     'Keyword model missing' 'flowProvider' 'analytic.*frozen.*live.*timeSeries'
bad  analyticNuZero      'analytic "flow uniform; U (0 0 0); nu 0;"' \
     'Keyword nu' 'is 0' 'must be > 0' 'analyticCoeffs'
bad  analyticNuNegative  'analytic "flow uniform; U (0 0 0); nu -1e-3;"' \
     'Keyword nu' 'must be > 0' 'kinematic viscosity'
bad  analyticFlowMissing 'analytic "U (0 0 0); nu 1e-3;"' \
     'Keyword flow missing' 'simpleShear.*rigidRotation' 'analyticCoeffs'
bad  analyticNuWrongType 'analytic "flow uniform; U (0 0 0); nu fast;"' \
     'analyticCoeffs.nu at line' 'expected scalar'
bad  analyticUMissing    'analytic "flow uniform; nu 1e-3;"' \
     "Keyword 'U' missing" 'flow uniform needs U' 'velocity \[m/s\]'
bad  analyticUWrongType  'analytic "flow uniform; U 5; nu 1e-3;"' \
     'analyticCoeffs.U at line' "Expected a '\('"
bad  liveInFiberFoam     'fcp flowProvider "{ model live; liveCoeffs { } }"' \
     'keyword U' 'function object' 'frozen or timeSeries'

# the cloud
bad  noCloud             'rm -r 0/lagrangian' \
     'No fibers at the start time 0' 'lagrangian/fiberCloud' 'fiberSeed'

bad  emptyCloud          'rm -r 0/lagrangian/fiberCloud/*' \
     'No fibers at the start time 0' 'holds no segments' 'fiberSeed'

# walls
bad  wallPatchUnknown    'wallWith "{ model wallPatches; wallPatchesCoeffs { patches (walls inlet); } }"' \
     'Keyword patches' 'inlet' 'matches no patch' 'Its wall patches: .*walls' 'wallPatchesCoeffs'
bad  wallPlanesPatchUnknown 'wallWith "{ model wallPlanes; wallPlanesCoeffs { patches (wals); } }"' \
     'Keyword patches' 'wals' 'matches no patch' 'Its wall patches: .*walls' 'wallPlanesCoeffs'
bad  wallPatchRegex      'wallWith "{ model wallPatches; wallPatchesCoeffs { patches (walls \"rib.*\"); } }"' \
     'rib\.\*' 'matches no patch' 'Its wall patches'
bad  wallPatchesWrongType 'wallWith "{ model wallPatches; wallPatchesCoeffs { patches walls; } }"' \
     'wallPatchesCoeffs.patches at line' "expected <int> or '\('"
bad  wallPatchesEmpty    'wallWith "{ model wallPatches; wallPatchesCoeffs { patches (); } }"' \
     'Keyword patches' 'empty list' 'wall patches: .*walls'
bad  wallCellSizeNegative 'wallWith "{ model wallPatches; wallPatchesCoeffs { cellSize -1; } }"' \
     'Keyword cellSize' 'is -1' 'must be >= 0' 'search grid'
bad  wallPlanarTolNegative 'wallWith "{ model wallPlanes; wallPlanesCoeffs { planarTol -1; } }"' \
     'Keyword planarTol' 'must be >= 0' 'wallPlanesCoeffs'
bad  wallModelUnknown    'wallWith "{ model wallPatchs; }"' \
     'Unknown wall type wallPatchs' 'wallPatches' 'wallPlanes'
bad  wallModelMissing    'wallWith "{ wallPatchesCoeffs { } }"' \
     'Keyword model missing' 'wallPatches' 'remove the wall dictionary'
bad  wallNotDict         'wallWith wallPatches' \
     'Keyword wall' 'is not a dictionary' 'wallPatches'

# the function object
# (fiber 0 moved onto the cut at x = 1 mm of the decomposition: the live
# provider samples each processor's own mesh, so it stops; docs/parallel.md)
bad  functionObjectParallel -b fo 'awk -F, -v OFS=, "\$1 == \"0\" { \$2 += 0.0003 } 1" constant/fibers.csv >f.csv; mv f.csv constant/fibers.csv; fiberSeed >log.fiberSeed 2>&1; decomposePar >log.decomposePar 2>&1; run="mpirun --oversubscribe -np 2 pimpleFoam -parallel"' \
     'segments on more than one processor' 'fiber 0 on processors 0 and 1' \
     "The live flow provider .* on each processor's own mesh" 'run serially'
# (pimpleFoam itself stops on the NaN by SIGFPE in its Courant number before
# the function objects start; without the trap the live provider names it)
bad  liveNaNU -b fo '"$PYTHON" "$setup" flow nanU --pimple --format binary --nan 0:3; cp nanU/0/U 0/U; rm -r nanU; run="env FOAM_SIGFPE=false pimpleFoam"' \
     'Field U' 'non-finite' 'cell 3' '0/U' "The solver's field U"
warn functionObjectNoCloud -b fo 'rm -r 0/lagrangian; run=pimpleFoam' \
     'no fibers at time 0' 'fiberSeed' 'runs without fibers'

# material, the stability guard (fiberStepGuard), unknown keywords
bad  materialEZero       'fcp material/E 0' \
     'Keyword E' 'must be a finite value > 0' 'valid range'
bad  materialSigmaUNegative 'fcp material/sigmaU -1e6' \
     'Keyword sigmaU' 'must be a finite value > 0' 'valid range'
bad  explicitBendingDt   'fcp material/E 1e12; fcp bending "{ model linearHinge; linearHingeCoeffs { implicit false; } }"; ctl deltaT 1e-4' \
     'exceeds the explicit limit' 'explicit bending of fiber' 'implicit true' 'Use deltaT <='
bad  contactStiffnessDt  'contactOn; fcp contact/excludedVolumeCoeffs/shearRateRef 1e6' \
     'exceeds the explicit limit' 'contact stiffness' 'shearRateRef' 'softer contact'
bad  overlappingFibers   'printf "9,0.0007,0.0004,0.0005\n9,0.0007,0.0005,0.0005\n9,0.0007,0.0006,0.0005\n" >>constant/fibers.csv; fiberSeed; contactOn' \
     'fiber 0, segment [12] and fiber 9, segment 0' 'beyond the bound' 'seeded crossing' 'reduce deltaT'
bad  crossingsNoZone     'fcp crossings "{ gate { faceZone nothere; } }"' \
     'crossings gate: no faceZone nothere' 'its faceZones' 'topoSet'
warn contactViscosityMismatch 'contactOn; fcp contact/excludedVolumeCoeffs/nu 1e3' \
     'contact law.s viscosity' 'lies outside the flow' 'Remove nu'
warn unknownKeyword      'fcp logIntervall 10; fcp breakage "{ model criticalAngle; criticalAngleCoeffs { } thetaCrit 0.1; }"' \
     'Unknown keyword logIntervall' 'Known here: .*logInterval' 'Unknown keyword thetaCrit' 'criticalAngleCoeffs'

# ---------------------------------------------------------------------------------
echo "badInput: $nBad stopping cases and $nWarn warning cases passed, ${#failed[@]} failed, in $((SECONDS - start)) s"
[ ${#failed[@]} -eq 0 ] || fail "badInput: failed cases: ${failed[*]}"
echo "badInput: passed"
