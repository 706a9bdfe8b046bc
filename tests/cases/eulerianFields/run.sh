#!/bin/bash
# The Eulerian fiber fields that the cloud writes at its write times
# (keyword eulerianFields of constant/<cloud>Properties, class
# fiberEulerianFields), on the fibersInBox mesh (20 x 10 x 10 cells):
#   aligned/  fiberFoam, four straight fibers along p = (1 2 2)/3 carried by
#             a uniform flow (writePrecision 17): A = p p, tr A = 1 in the
#             cells holding them, sum alpha V = fiber volume
#   general/  fiberFoam, the tutorial's fibers (one bent) in simple shear
#             with bending (the tutorial's writePrecision 10)
#   off/      general without the keyword (the default): no field files
#   bad/      an unknown field name: FatalIOError naming eulerianFields
#   flow/     pimpleFoam (the jefferyOrbit Couette channel, started from
#             rest) with the fiberCloud function object of a cloud named
#             "fibers": fiberA.fibers and fiberVolumeFraction.fibers in the
#             flow case's time directories, nothing else added there
# Each case with fields is copied to <case>.pp, the fields are removed
# there and fiberPostProcess recomputes them from the written cloud;
# check.py compares both and the analytic values; foamToVTK must read the
# fields as volSymmTensorField/volScalarField.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary postProcess foamToVTK fiberSeed \
    fiberFoam fiberPostProcess pimpleFoam

fields="eulerianFields (fiberA fiberVolumeFraction)"

setEntry()
{
    foamDictionary -entry "$1" -set "$2" "$3" >/dev/null \
        || fail "could not set $1 in $3"
}

# A fiberFoam case from the fibersInBox tutorial:
#   <name> <flow> <bending> [<writePrecision> <fibers.csv>]
fiberCase()
{
    local name="$1" flow="$2" bending="$3"
    mkdir -p "$name"
    cp -r "$FIBERFOAM_DIR/tutorials/fibersInBox"/. "$name"/
    if [ $# -gt 3 ]
    then
        setEntry writePrecision "$4" "$name/system/controlDict"
        cp "$5" "$name/constant/fibers.csv" || fail "cp $5"
    fi
    (
        cd "$name" || exit 1
        setEntry flowProvider/analyticCoeffs "{ $flow nu 1e-3; }" \
            constant/fiberCloudProperties
        setEntry bending "{ model $bending; }" constant/fiberCloudProperties
        runStep blockMesh
        runStep fiberSeed
        runStep postProcess -func writeCellVolumes -time 0
    ) || fail "setting up $name"
}

# Run fiberFoam, then fiberPostProcess on a copy without the fields
runWithCopy()
{
    local name="$1"
    ( cd "$name" && runStep fiberFoam ) || fail "fiberFoam in $name"
    rm -rf "$name.pp"
    cp -r "$name" "$name.pp"
    rm -f "$name.pp"/[0-9]*/fiberA* "$name.pp"/[0-9]*/fiberVolumeFraction*
    ( cd "$name.pp" && runStep fiberPostProcess ) || fail "fiberPostProcess in $name.pp"
}

rm -rf "$runDir"
mkdir -p "$runDir"
cd "$runDir" || fail "cannot enter $runDir"

# aligned: uniform flow, the fibers translate without turning
# (17 digits from the seeding on: the directions round-trip exactly)
fiberCase aligned "flow uniform; U (0.02 0.01 0);" linearHinge 17 \
    "$testDir/aligned.csv"
echo "$fields;" >> aligned/constant/fiberCloudProperties
runWithCopy aligned
( cd aligned && runStep foamToVTK -fields '(fiberA fiberVolumeFraction)' -latestTime ) \
    || fail "foamToVTK of the fields"

# general: simple shear, gdot t = 0.5 over the run: the fibers turn and bend
fiberCase general "flow simpleShear; shearRate 50;" linearHinge
cp -r general off
cp -r general bad
echo "$fields;" >> general/constant/fiberCloudProperties
runWithCopy general

# off: the default, no keyword
( cd off && runStep fiberFoam ) || fail "fiberFoam in off"

# bad: an unknown name must stop with an IO error naming the keyword
echo "eulerianFields (fiberA alpha);" >> bad/constant/fiberCloudProperties
(
    cd bad || exit 1
    if fiberFoam > log.fiberFoam 2>&1
    then
        fail "fiberFoam accepted eulerianFields (fiberA alpha)"
    fi
    grep -q "FOAM FATAL IO ERROR" log.fiberFoam \
        || fail "bad: no FOAM FATAL IO ERROR (log.fiberFoam)"
    grep -q "keyword eulerianFields: unknown field alpha" log.fiberFoam \
        || fail "bad: the error does not name eulerianFields and alpha (log.fiberFoam)"
) || fail "bad"

# flow: the fiberCloud function object in pimpleFoam, cloud "fibers"
cp -r "$FIBERFOAM_DIR/tutorials/jefferyOrbit/couette" flow
cp "$FIBERFOAM_DIR/tests/cases/functionObject/fvSolution.pimple" flow/system/fvSolution
(
    cd flow || exit 1
    cp -r 0.orig 0
    runStep blockMesh
    setEntry ddtSchemes/default Euler system/fvSchemes
    for e in "application pimpleFoam" "endTime 0.1" "deltaT 0.01" \
             "writeControl timeStep" "writeInterval 5" "writePrecision 17"
    do
        setEntry "${e%% *}" "${e#* }" system/controlDict
    done
    cat >> system/controlDict <<'EOF'
functions
{
    fibers
    {
        type        fiberCloud;
        libs        ("libfiberCloud.so");
        cloud       fibers;
    }
}
EOF
    sed 's/^cloud .*/cloud fibers;/' \
        "$FIBERFOAM_DIR/tutorials/jefferyOrbit/fibers/system/fiberSeedDict" \
        > system/fiberSeedDict || fail "fiberSeedDict"
    cp "$FIBERFOAM_DIR/tutorials/jefferyOrbit/fibers/constant/fiberCloudProperties" \
        constant/fibersProperties || fail "fibersProperties"
    setEntry flowProvider "{ model live; liveCoeffs { interpolation cellPoint; } }" \
        constant/fibersProperties
    setEntry orientationInterval 0 constant/fibersProperties
    echo "$fields;" >> constant/fibersProperties
    "$PYTHON" "$FIBERFOAM_DIR/tutorials/jefferyOrbit/makeFibers.py" > constant/fibers.csv \
        || fail "makeFibers.py"
    runStep fiberSeed
    runStep postProcess -func writeCellVolumes -time 0
    runStep pimpleFoam
) || fail "flow"
rm -rf flow.pp
cp -r flow flow.pp
rm -f flow.pp/[0-9]*/fiberA* flow.pp/[0-9]*/fiberVolumeFraction*
( cd flow.pp && runStep fiberPostProcess -cloud fibers ) || fail "fiberPostProcess in flow.pp"

"$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py"
echo "eulerianFields: passed"
