#!/bin/bash
# The fiberCloud function object inside unmodified solvers.
# 1. simpleFoam refuses it: the jefferyOrbit Couette case (steadyState ddt)
#    with the function object must stop with the message that names
#    flowProvider frozen.
# 2. pimpleFoam Couette: the converged simpleFoam field as initial
#    condition (u = (y, 0, 0), kept by pimpleFoam), Euler ddt, deltaT 0.01;
#    one rp 10 fiber (beadChain, four stiff segments) seeded into the flow
#    case and advanced by the function object each solver step with
#    flowProvider live. check.py compares its Jeffery period with the
#    closed form and checks that the cloud was written at the write time.
# 3. Unsteady flow (unsteady.py: pimpleFoam, uniform u(t) = 0.3 + 0.2 sin(pi t/2)
#    from a uniformFixedValue sine inlet), one rigid rod: deltaT 0.04, 0.02,
#    0.01 without sub-cycles (the AB2 error must be second order: live
#    samples the flow at the step's start), deltaT 0.04 with nSubCycles 4 and
#    with maxFiberDeltaT 0.01 (checkUnsteady.py: errors against the closed
#    form and the error analysis); bad nSubCycles / maxFiberDeltaT must stop
#    with a FatalIOError naming the keyword.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh simpleFoam pimpleFoam foamDictionary fiberSeed
freshCase "$FIBERFOAM_DIR/tutorials/jefferyOrbit"
cp "$testDir/functions" "$testDir/fvSolution.pimple" .

(
    cd couette || exit 1
    cp -r 0.orig 0
    runStep blockMesh
    runStep simpleFoam
) || fail "the Couette flow (couette/)"

# 1. simpleFoam with the function object must refuse
cp -r couette steady
(
    cd steady || exit 1
    rm -rf 100
    cat ../functions >> system/controlDict
    if simpleFoam > log.simpleFoam 2>&1
    then
        fail "simpleFoam ran with the fiberCloud function object"
    fi
    grep -q "needs a transient solver" log.simpleFoam \
        || { tail -20 log.simpleFoam; fail "simpleFoam: no 'needs a transient solver' message"; }
    grep -q "flowProvider frozen" log.simpleFoam \
        || fail "simpleFoam: the message does not name flowProvider frozen"
) || fail "steady"

# 2. pimpleFoam Couette with the fibers
cp -r couette transient
(
    cd transient || exit 1
    rm -rf 0 && mv 100 0 && rm -f 0/phi && rm -rf 0/uniform
    cp ../fvSolution.pimple system/fvSolution
    foamDictionary -entry ddtSchemes/default -set Euler system/fvSchemes >/dev/null || fail "ddt"
    for e in "application pimpleFoam" "endTime 40" "deltaT 0.01" \
             "writeControl runTime" "writeInterval 40"
    do
        foamDictionary -entry "${e%% *}" -set "${e#* }" system/controlDict >/dev/null \
            || fail "controlDict ${e%% *}"
    done
    cat ../functions >> system/controlDict
    cp ../fibers/system/fiberSeedDict system/
    cp ../fibers/constant/fiberCloudProperties constant/
    foamDictionary -entry flowProvider -set "{ model live; liveCoeffs { interpolation cellPoint; } }" \
        constant/fiberCloudProperties >/dev/null || fail "flowProvider live"
    "$PYTHON" ../makeFibers.py --rp 10 > constant/fibers.csv || fail "makeFibers.py"
    runStep fiberSeed
    runStep pimpleFoam
    grep -q "fiberCloud fiberCloud (function object fibers): 1 fibers" log.pimpleFoam \
        || fail "pimpleFoam: the function object did not start with 1 fiber"
) || fail "transient"

"$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py"

# 3. Unsteady flow: live without lag, sub-cycling
cp "$testDir/unsteady.py" .
unsteadyRun()  # <case> <deltaT> [function object entries]
{
    "$PYTHON" unsteady.py "$@" || fail "unsteady.py $*"
    (
        cd "$1" || exit 1
        runStep blockMesh
        runStep fiberSeed
        runStep pimpleFoam
    ) || fail "unsteady case $1"
}
unsteadyRun u0.04 0.04
unsteadyRun u0.02 0.02
unsteadyRun u0.01 0.01
unsteadyRun s0.04x4 0.04 "nSubCycles 4;"
grep -q "nSubCycles 4" s0.04x4/log.pimpleFoam || fail "nSubCycles 4 not reported"
unsteadyRun m0.04 0.04 "maxFiberDeltaT 0.01;"
for bad in "nSubCycles 0;" "nSubCycles 2.5;" "maxFiberDeltaT 0;" "maxFiberDeltaT -1;"
do
    key="${bad%% *}"
    "$PYTHON" unsteady.py bad 0.04 "$bad" || fail "unsteady.py bad"
    (
        cd bad || exit 1
        runStep blockMesh
        runStep fiberSeed
        if pimpleFoam > log.pimpleFoam 2>&1
        then
            fail "pimpleFoam ran with $bad"
        fi
        grep -q "FOAM FATAL IO ERROR" log.pimpleFoam && grep -q "$key" log.pimpleFoam \
            || { tail -20 log.pimpleFoam; fail "$bad: no FatalIOError naming $key"; }
    ) || fail "bad value $bad"
    rm -rf bad
done
"$PYTHON" "$testDir/checkUnsteady.py" "$runDir" || fail "checkUnsteady.py"

# 4. Restart of pimpleFoam with the function object and an adjustable time
#    step (maxCo 0.05: deltaT follows u(t), ~0.025 with all digits in use;
#    writeControl runTime, writeInterval 1, binary, writePrecision 17 (the
#    boundary values of binary fields are written as text)): the write
#    times are 0.99661529 and 2.01760973, time names of 8 digits, 1.9e-9 s
#    from the values. Restarted from the first with restoreTime (default)
#    the fibers and the solver's U at the end must equal the uninterrupted
#    run's byte for byte; control: with restoreTime false (the solver
#    continues from the time name's value) they must differ.
"$PYTHON" unsteady.py aFull 0.01 || fail "unsteady.py aFull"
(
    cd aFull || exit 1
    for e in "writeControl runTime" "writeInterval 1" "endTime 2" "writeFormat binary" \
             "writePrecision 17" "adjustTimeStep yes" "maxCo 0.05" "maxDeltaT 1"
    do
        foamDictionary -entry "${e%% *}" -set "${e#* }" system/controlDict >/dev/null \
            || fail "controlDict ${e%% *}"
    done
    runStep blockMesh
    runStep fiberSeed
    runStep pimpleFoam
) || fail "adjustable run"
times=$(cd aFull && ls -d [0-9]* | sort -g | tr '\n' ' ')
read -r _ mid last <<< "$times"
[ -n "$last" ] && [ -d "aFull/$mid/lagrangian/fiberCloud" ] || fail "adjustable run: written times '$times', expected 0 and two more"
for c in aRestarted aNoRestore
do
    cp -r aFull "$c"
    (
        cd "$c" || exit 1
        rm -rf "$last" postProcessing
        foamDictionary -entry startFrom -set latestTime system/controlDict >/dev/null || fail "startFrom"
        if [ "$c" = aNoRestore ]
        then
            foamDictionary -entry functions/fibers/restoreTime -set false system/controlDict >/dev/null \
                || fail "restoreTime false"
        fi
        runStep pimpleFoam
        [ -d "$last" ] || fail "$c: time $last not written (written: $(ls -d [0-9]* | tr '\n' ' '))"
    ) || fail "adjustable restart $c"
done
grep -q "the solver's time set to the cloud's clock" aRestarted/log.pimpleFoam \
    || fail "aRestarted: the clock was not put back into the solver's Time"
n=0
d=0
for f in aFull/"$last"/lagrangian/fiberCloud/* aFull/"$last"/uniform/lagrangian/fiberCloud/* aFull/"$last"/U
do
    cmp "$f" "aRestarted/${f#aFull/}" || fail "adjustable restart: ${f#aFull/} differs"
    cmp -s "$f" "aNoRestore/${f#aFull/}" || d=$((d + 1))
    n=$((n + 1))
done
[ "$d" -gt 0 ] || fail "control: the restart without restoreTime gave the same files: the test cannot tell"
echo "functionObject: pimpleFoam restart (adjustable deltaT, time names of 8 digits): $n files at t = $last"\
     "identical; with restoreTime false $d differ"
echo "functionObject: passed"
