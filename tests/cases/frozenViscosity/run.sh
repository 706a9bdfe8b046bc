#!/bin/bash
# The frozen provider's viscosity against the flow solver's own written one
# (flowLevel, which frozen and timeSeries read a flow case with; the bound
# is derived in tests/foam/Test-flowLevelViscosity):
# 1. simpleFoam, BirdCarreau, on the jefferyOrbit Couette mesh, 5 iterations
#    from rest (so the strain rate, hence nu, varies across the gap), every
#    iteration written with writePrecision 16: nu from U of an iteration
#    must equal the nu simpleFoam wrote at that iteration within the bound
#    (ratio <= 1), and must not (ratio > 1) for U of the iteration before:
#    the check can tell a one-step lag.
# 2. interFoam, the water a BirdCarreau phase (the interFoamMixture
#    channel with a Poiseuille U), two steps written: the nu1 written at
#    step 2 must equal flowLevel's eta/rho1 from U of step 1 in the water
#    cells (interFoam corrects the mixture before its U solve), and not
#    from U of step 2.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh simpleFoam interFoam setFields foamDictionary Test-flowLevelViscosity
freshCase "$FIBERFOAM_DIR/tutorials/jefferyOrbit"

# check <expect: match|lag> <label> Test-flowLevelViscosity arguments...
check()
{
    local expect="$1" label="$2" line
    shift 2
    runStep -s "$label" Test-flowLevelViscosity -precision 16 "$@"
    line=$(grep "^ratio" "log.Test-flowLevelViscosity.$label") || fail "$label: no result"
    echo "$label ($expect): $line"
    "$PYTHON" - "$expect" "$line" <<'PY' || fail "$label: expected $expect"
import sys
expect, words = sys.argv[1], sys.argv[2].split()
v = dict(zip(words[0::2], map(float, words[1::2])))
# nu must vary over the compared cells, or the check says little
varies = v["nuMax"] > 1.01*v["nuMin"] and v["cells"] > 0
sys.exit(0 if varies and (v["ratio"] <= 1) == (expect == "match") else 1)
PY
}

(
    cd couette || exit 1
    cp -r 0.orig 0
    cp "$testDir/couette.transportProperties" constant/transportProperties
    for e in "endTime 5" "writeInterval 1" "writePrecision 16"
    do
        foamDictionary -entry "${e%% *}" -set "${e#* }" system/controlDict >/dev/null \
            || fail "controlDict ${e%% *}"
    done
    runStep blockMesh
    runStep simpleFoam
    [ -f 5/nu ] || fail "simpleFoam wrote no nu at iteration 5"
) || fail "couette"
check match simpleFoam.same -flowCase couette -UTime 5 -nuTime 5 -field nu
check lag simpleFoam.previous -flowCase couette -UTime 4 -nuTime 5 -field nu

mix="$testDir/../interFoamMixture"
cp -r "$testDir/../poiseuilleInterpolation/channel" twoPhase
(
    cd twoPhase || exit 1
    mkdir -p 0
    "$PYTHON" "$testDir/../poiseuilleInterpolation/setup.py" mesh 11 . || fail "setup.py mesh"
    runStep blockMesh
    "$PYTHON" "$testDir/../poiseuilleInterpolation/setup.py" U 11 . || fail "setup.py U"
    cp "$testDir/twoPhase.transportProperties" constant/transportProperties
    cp "$mix/setFieldsDict" system/
    cp "$mix/alpha.water" "$mix/live/p_rgh" 0/
    cp "$mix/live/g" "$mix/live/turbulenceProperties" constant/
    cp "$mix/live/fvSchemes" "$mix/live/fvSolution" system/
    runStep setFields
    for e in "application interFoam" "endTime 0.002" "deltaT 0.001" \
             "writeControl timeStep" "writeInterval 1" "writePrecision 16" \
             "adjustTimeStep no" "maxCo 1" "maxAlphaCo 1"
    do
        foamDictionary -entry "${e%% *}" -set "${e#* }" system/controlDict >/dev/null \
            || fail "controlDict ${e%% *}"
    done
    runStep interFoam
    [ -f 0.002/nu1 ] || fail "interFoam wrote no nu1 at 0.002"
) || fail "twoPhase"
check match interFoam.previous -flowCase twoPhase -UTime 0.001 -nuTime 0.002 -field nu1 -phase water
check lag interFoam.same -flowCase twoPhase -UTime 0.002 -nuTime 0.002 -field nu1 -phase water
echo "frozenViscosity: passed"
