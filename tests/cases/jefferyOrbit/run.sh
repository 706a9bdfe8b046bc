#!/bin/bash
# Jeffery orbits on a real simpleFoam result: the jefferyOrbit tutorial's
# Couette flow (blockMesh + simpleFoam), then the tutorial's four rigid
# fibers (rp 10..40, 4 segments, stiff implicit hinges) with fiberFoam for
# beadChain and slenderBody, each with flowProvider frozen (the simpleFoam
# field, cellPoint interpolation) and analytic (the core's simpleShear).
# check.py compares the periods frozen vs analytic and with the closed forms.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh simpleFoam foamDictionary fiberSeed fiberFoam
freshCase "$FIBERFOAM_DIR/tutorials/jefferyOrbit"

(
    cd couette || exit 1
    cp -r 0.orig 0
    runStep blockMesh
    runStep simpleFoam
) || fail "the Couette flow (couette/)"

for model in beadChain slenderBody
do
    for provider in frozen analytic
    do
        dir="fibers-$model-$provider"
        cp -r fibers "$dir"
        (
            cd "$dir" || exit 1
            cp -r ../couette/constant/polyMesh constant/
            "$PYTHON" ../makeFibers.py --translating > constant/fibers.csv || fail "makeFibers.py"
            for e in "hydrodynamics/model $model" "flowProvider/model $provider"
            do
                # shellcheck disable=SC2086
                foamDictionary -entry ${e% *} -set ${e#* } constant/fiberCloudProperties \
                    >/dev/null || fail "could not set ${e% *} in $dir"
            done
            runStep fiberSeed
            runStep fiberFoam
            grep -q "fibers 5, segments 20" log.fiberFoam \
                || fail "$dir: no progress line with 4 fibers, 16 segments"
        ) || fail "$dir"
    done
done
grep -q "the fiber case's mesh" fibers-beadChain-frozen/log.fiberFoam \
    || fail "frozen: the fiber case's mesh was not recognised as the flow mesh"

"$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py"
echo "jefferyOrbit: passed"
