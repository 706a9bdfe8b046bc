#!/bin/bash
# A bad constant/fiberCloudProperties stops fiberFoam at read time with a
# FOAM FATAL IO ERROR that names the keyword (and, for a model name, the
# valid choices). Base case: the jefferyOrbit fibers with flowProvider
# analytic (a good run first), then one mistake per run.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary fiberSeed fiberFoam
freshCase "$FIBERFOAM_DIR/tutorials/jefferyOrbit/fibers"
props=constant/fiberCloudProperties
good="$runDir/fiberCloudProperties.good"

runStep blockMesh -dict "$FIBERFOAM_DIR/tutorials/jefferyOrbit/couette/system/blockMeshDict"
"$PYTHON" "$FIBERFOAM_DIR/tutorials/jefferyOrbit/makeFibers.py" --rp 10 > constant/fibers.csv \
    || fail "makeFibers.py"
runStep fiberSeed
foamDictionary -entry flowProvider/model -set analytic "$props" >/dev/null \
    || fail "could not select flowProvider analytic"
foamDictionary -entry endTime -set 0.1 system/controlDict >/dev/null || fail "endTime"
cp "$props" "$good"
runStep -s good fiberFoam

n=0
# expectError "<description>" "<grep -E pattern>"... -- <foamDictionary args> [++ <more args>]
expectError()
{
    local what="$1"; shift
    local patterns=()
    while [ "$1" != "--" ]
    do
        patterns+=("$1"); shift
    done
    shift
    n=$((n + 1))
    cp "$good" "$props"
    local args=()
    while [ $# -gt 0 ]
    do
        if [ "$1" = "++" ]
        then
            foamDictionary "${args[@]}" "$props" >/dev/null 2>&1 || fail "($what) foamDictionary ${args[*]} failed"
            args=()
        else
            args+=("$1")
        fi
        shift
    done
    foamDictionary "${args[@]}" "$props" >/dev/null 2>&1 || fail "($what) foamDictionary ${args[*]} failed"
    local log="log.fiberFoam.bad$n"
    if fiberFoam >"$log" 2>&1
    then
        fail "($what) fiberFoam ran with a bad $props (log: $runDir/$log)"
    fi
    grep -q "FOAM FATAL IO ERROR" "$log" || { tail -20 "$log"; fail "($what) no FOAM FATAL IO ERROR in $log"; }
    local p
    for p in "${patterns[@]}"
    do
        grep -qE "$p" "$log" || { tail -20 "$log"; fail "($what) '$p' not in $log"; }
    done
    echo "ok: $what"
}

expectError "missing material/E" "'E'" "material" -- -entry material/E -remove
expectError "missing material block" "'material'" -- -entry material -remove
expectError "rho <= 0" "'rho'" -- -entry material/rho -set -1000
expectError "mistyped hydrodynamics model" "Unknown hydrodynamics type beadChian" "slenderBody" \
    -- -entry hydrodynamics/model -set beadChian
expectError "slenderBody nGauss out of range" "'nGauss'" \
    -- -entry hydrodynamics/model -set slenderBody ++ -entry hydrodynamics/slenderBodyCoeffs -set "{ nGauss 7; }"
expectError "mistyped flowProvider model" "Unknown flowProvider type frozn" "analytic" "frozen" \
    -- -entry flowProvider/model -set frozn
expectError "missing shearRate" "'shearRate'" "analyticCoeffs" \
    -- -entry flowProvider/analyticCoeffs/shearRate -remove
expectError "mistyped analytic flow" "Unknown analytic flow simpleSheer" "flow" \
    -- -entry flowProvider/analyticCoeffs/flow -set simpleSheer
expectError "mistyped integrator model" "Unknown integrator type adamsBashforth3" "euler" \
    -- -entry integrator/model -set adamsBashforth3
expectError "missing integrator model" "'model'" "integrator" -- -entry integrator/model -remove
expectError "mistyped bending model" "Unknown bending type linearHing" "linearHinge" "none" \
    -- -entry bending/model -set linearHing
expectError "frozen flow case missing" "keyword case" \
    -- -entry flowProvider/model -set frozen ++ -entry flowProvider/frozenCoeffs/case -set '"../noSuchCase"'

ev="{ model excludedVolume; excludedVolumeCoeffs { nu 1; shearRateRef 1; } }"
expectError "mistyped contact model" "Unknown contact type excludedVolum" "excludedVolume" "none" \
    -- -entry contact -set "{ model excludedVolum; }"
expectError "missing shearRateRef" "'shearRateRef'" "excludedVolumeCoeffs" \
    -- -entry contact -set "{ model excludedVolume; excludedVolumeCoeffs { nu 1; } }"
expectError "Bev <= 0" "'Bev'" \
    -- -entry contact -set "{ model excludedVolume; excludedVolumeCoeffs { nu 1; shearRateRef 1; Bev -1; } }"
expectError "wall without contact" "wall acts through the contact law" \
    -- -entry wall -set "{ model wallPlanes; }"
expectError "friction mu < 0" "'mu'" "coulombCoeffs" \
    -- -entry contact -set "$ev" ++ -entry friction -set "{ model coulomb; coulombCoeffs { mu -0.1; } }"
expectError "mistyped breakage model" "Unknown breakage type criticalAngel" "criticalAngle" \
    -- -entry breakage -set "{ model criticalAngel; }"
expectError "breakagePeriod 0" "'breakagePeriod'" \
    -- -entry breakage -set "{ model criticalAngle; criticalAngleCoeffs { breakagePeriod 0; } }"
expectError "unknown accuracy preset" "accuracy slow: not a preset" "fast, balanced" \
    -- -entry accuracy -set slow
expectError "adjustTimeStepCoeffs maxStrain <= 0" "'maxStrain'" \
    -- -entry adjustTimeStepCoeffs -set "{ maxStrain -1; }"

echo "fiberCloudPropertiesErrors: passed ($n bad dictionaries)"
