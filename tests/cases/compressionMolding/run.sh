#!/bin/bash
# SMC compression molding, small (tutorials/compressionMolding -test): 290
# bundles of 4 segments at 10 % in the 9.6 mm gap, squeezed at 1 cm/s to
# 33 % coverage (flowProvider analytic squeeze, moving wallPlanes) with the
# four settings: passiveTracer, no contacts, contacts, contacts + friction.
# Then the bad-input stops of the new keywords. check.py states the checks
# and their margins.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam foamDictionary
freshCase "$FIBERFOAM_DIR/tutorials/compressionMolding"

./Allrun -test > log.Allrun 2>&1 || { tail -30 log.Allrun; fail "Allrun -test"; }
sed -n '/edge depletion/,$p' log.Allrun

"$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py"

# Bad input: each must stop at start-up with a FatalIOError naming the keyword
badRun()
{
    local name="$1" entry="$2" value="$3" expect="$4"
    rm -rf "bad-$name"
    cp -r mold-contact "bad-$name"
    (
        cd "bad-$name" || exit 1
        rm -rf 0.[0-9]*
        if [ "$value" = "REMOVE" ]
        then
            foamDictionary -entry "$entry" -remove constant/fiberCloudProperties >/dev/null
        else
            foamDictionary -entry "$entry" -set "$value" constant/fiberCloudProperties >/dev/null
        fi || exit 1
        fiberFoam > log.fiberFoam 2>&1 && exit 1
        grep -q "FOAM FATAL" log.fiberFoam && grep -q -- "$expect" log.fiberFoam
    ) || fail "bad input $name: no FatalError with '$expect' (bad-$name/log.fiberFoam)"
}
badRun noH0 flowProvider/analyticCoeffs/h0 REMOVE "h0"
badRun negativeH0 flowProvider/analyticCoeffs/h0 -1e-3 "h0"
badRun zeroSpeed flowProvider/analyticCoeffs/closingSpeed 0 "closingSpeed"
badRun badFlow flowProvider/analyticCoeffs/flow squish "squeeze"
badRun movingPatch wall/wallPlanesCoeffs/moving/patches "(nowhere)" "nowhere"
badRun movingSpeed wall/wallPlanesCoeffs/moving/closingSpeed -0.01 "closingSpeed"
# The plates may not pass each other, nor the flow's gap close
badRun platesClosed wall/wallPlanesCoeffs/moving/startTime -1 "plates have closed"
badRun gapClosed flowProvider/analyticCoeffs/startTime -1 "the gap has closed"
echo "compressionMolding: passed"
