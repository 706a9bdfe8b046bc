#!/bin/bash
# fiberFitCI on a dilute, non-interacting cloud of rigid fibers in simple
# shear (issue 10, section 4): 19 rigid bead-chain fibers (rp 10, planar
# mode, flowProvider analytic simpleShear, no contact model), centred on
# the streamline y = 0 where u = 0, in-plane orientations spread over
# [0, pi); fiberFoam for 20 s (gdot dt = 0.01, written every 1 s); then
# fiberFitCI with the closure-free option on a control volume holding all
# of them (and with the hybrid closure, reported). check.py derives the
# noise floor (AB2's phase error of the fibers' Jeffery rotation mapped
# through dA/dC_I) and checks that C_I lies at it; also that a bad closure
# keyword and a radius 0 stop with a FatalIOError naming the dictionary and
# the keyword. The
# same in 3-D (threeD/: a mesh two cells thick, directions out of the
# plane, the 3-D Folgar-Tucker form).
# The synthetic recovery of C_I = 0.005 is in the core's unit tests
# (tests/unit/orientation: the 3-D and planar closures, the closure-free
# ensemble): a cloud whose A(t) is a given Folgar-Tucker solution cannot be
# written without a solver run.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh topoSet foamDictionary fiberSeed fiberFoam fiberFitCI
freshCase "$testDir/case"
"$PYTHON" "$testDir/makeCloud.py" > constant/fibers.csv || fail "makeCloud.py"
runStep blockMesh
runStep topoSet
runStep fiberSeed
runStep fiberFoam
grep -q "planar mode" log.fiberFoam || fail "fiberFoam did not run in the planar mode"

runStep -s closureFree fiberFitCI
cp -r postProcessing/fiberFitCI fitClosureFree
foamDictionary -entry closure -set hybrid system/fiberFitCIDict >/dev/null \
    || fail "could not set closure hybrid"
foamDictionary -entry plots -set false system/fiberFitCIDict >/dev/null \
    || fail "could not set plots false"
runStep -s hybrid fiberFitCI
cp -r postProcessing/fiberFitCI fitHybrid

# Bad input: FatalIOError naming the dictionary and the keyword
foamDictionary -entry closure -set cubic system/fiberFitCIDict >/dev/null \
    || fail "could not set closure cubic"
if fiberFitCI > log.fiberFitCI.bad 2>&1
then
    fail "fiberFitCI accepted closure cubic"
fi
grep -q "FOAM FATAL IO ERROR" log.fiberFitCI.bad \
    && grep -q "Keyword closure cubic" log.fiberFitCI.bad \
    && grep -q "fiberFitCIDict" log.fiberFitCI.bad \
    || { cat log.fiberFitCI.bad 1>&2; fail "closure cubic: no FatalIOError naming fiberFitCIDict and the keyword"; }
foamDictionary -entry closure -set closureFree system/fiberFitCIDict >/dev/null \
 && foamDictionary -entry controlVolumes/cloud/radius -set 0 system/fiberFitCIDict >/dev/null \
    || fail "could not set radius 0"
if fiberFitCI > log.fiberFitCI.bad2 2>&1
then
    fail "fiberFitCI accepted radius 0"
fi
grep -q "FOAM FATAL IO ERROR" log.fiberFitCI.bad2 \
    && grep -q "Keyword radius 0" log.fiberFitCI.bad2 \
    && grep -q "fiberFitCIDict" log.fiberFitCI.bad2 \
    || { cat log.fiberFitCI.bad2 1>&2; fail "radius 0: no FatalIOError naming fiberFitCIDict and the keyword"; }

# The same in 3-D: the mesh two cells thick between walls at z = +-0.1 m
# (no empty direction: no planar mode), directions out of the plane
mkdir threeD || fail "mkdir threeD"
cp -r system constant threeD/ && rm -rf threeD/constant/polyMesh
(
    cd threeD || exit 1
    cp "$testDir/case/system/fiberFitCIDict" system/ || exit 1
    foamDictionary -entry plots -set false system/fiberFitCIDict >/dev/null || exit 1
    foamDictionary -entry controlVolumes/zone -remove system/fiberFitCIDict >/dev/null || exit 1
    sed -i -e 's/-0\.05)/-0.1)/g' -e 's/ 0\.05)/ 0.1)/g' -e 's/(40 10 1)/(40 10 2)/' \
        -e 's/frontAndBack { type empty;/frontAndBack { type wall;/' system/blockMeshDict
    grep -q "frontAndBack { type wall;" system/blockMeshDict || exit 1
    "$PYTHON" "$testDir/makeCloud.py" --3d > constant/fibers.csv || exit 1
    runStep blockMesh
    runStep topoSet
    runStep fiberSeed
    runStep fiberFoam
    if grep -q "planar mode" log.fiberFoam; then exit 1; fi
    runStep fiberFitCI
) || fail "the 3-D case (threeD/)"

"$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py"
echo "fiberFitCI: passed"
