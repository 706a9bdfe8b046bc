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
echo "functionObject: passed"
