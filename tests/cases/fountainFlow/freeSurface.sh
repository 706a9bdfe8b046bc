#!/bin/bash
# The free-surface rule (freeSurface alphaProjection, docs/model.md "Fibers
# at a free surface") on a frozen two-phase field that carries fibers
# across the interface: the fountain test mesh (tutorials/fountainFlow,
# size test: 30 x 12 cells of 1/6 mm), alpha.polymer = 1 for x < 3.5 mm
# (setFields: a sharp interface on the face x = 3.5 mm) and a uniform
# U = (0.047, 0, 0) m/s written over the solved field, i.e. straight
# through the interface (0.047, not 0.05: a centre moved by exactly
# 2e-6 m per step lands on the face x = 3.5 mm to roundoff, where
# cellCentreGradient's alpha jumps from 0.75 to 0.25 and the side a point
# is seen on is roundoff). Four carbon fibers (5 x 0.1 mm, d 7 um) start
# 0.3-0.9 mm before it and are carried 0.94 mm in 0.02 s.
#  - freeSurface none: segments end up in the gas (the gas-phase warning):
#    the rule is needed here;
#  - alphaProjection, cellPoint and cellCentreGradient: at every write
#    time the cloud's own check logs the lowest alpha.polymer at the
#    segment centres >= 0.5, and independently every written centre lies
#    at x <= 3.5 mm + 1e-9 m (both interpolations of this sharp field have
#    alpha >= 0.5 exactly on x <= 3.5 mm, the interface face; 1e-9 m is
#    far above the roundoff of the tracked centres, 1e-18 m, and far below
#    a cell); the fibers have reached the surface and stay whole (the
#    guard's invariants): the leading centre within 0.7 cells of it at the
#    end (a projection puts it on alpha 0.501 of the linearised field,
#    0.001 cells before the face with cellPoint, 0.5 cells with
#    cellCentreGradient, whose gas cell's alpha is 0.25 - 0.5 (x - x_f)/dx);
#  - bad input: alphaTarget 0.5 (FatalIOError naming the keyword), the
#    rule on a single-phase flow (FatalIOError), a fiber seeded in the
#    bulk of the gas (FatalError: it cannot be brought back).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh setFields foamDictionary fiberSeed fiberFoam
tut="$testDir/../../../tutorials/fountainFlow"
rm -rf "$runDir"; mkdir -p "$runDir"; cd "$runDir" || fail "cannot enter $runDir"

"$PYTHON" "$tut/fountainCase.py" case frozen test || fail "fountainCase.py case"
(
    cd frozen || exit 1
    runStep blockMesh
    cp 0/alpha.polymer.orig 0/alpha.polymer
    runStep setFields
    foamDictionary -entry internalField -set "uniform (0.047 0 0)" 0/U >/dev/null || fail "U"
) || fail "frozen"

# The fiber case: 4 fibers of 5 hinges-to-hinges 0.1 mm, along x (two),
# at 45 degrees in x-y and at 30 degrees out of the plane
mkdir -p fibers/constant fibers/system
(
    cd fibers || exit 1
    cp -r ../frozen/constant/polyMesh constant/
    cp ../frozen/system/fvSchemes ../frozen/system/fvSolution system/
    "$PYTHON" "$tut/fountainCase.py" fibers . test series:../frozen || fail "fountainCase.py fibers"
    p=constant/fiberCloudProperties
    foamDictionary -entry flowProvider -set \
        "{ model frozen; frozenCoeffs { case \"../frozen\"; time 0; interpolation cellPoint; } }" \
        $p >/dev/null || fail "flowProvider frozen"
    "$PYTHON" - > constant/fibers.csv <<'PY'
import math
fibers = [((2.6e-3, 0.0, 3e-4), (1, 0, 0)), ((3.0e-3, 3e-4, 2e-4), (1, 0, 0)),
          ((2.7e-3, -4e-4, 3e-4), (math.sqrt(0.5), math.sqrt(0.5), 0)),
          ((2.8e-3, 2e-4, 3e-4), (math.cos(math.pi/6), 0, math.sin(math.pi/6)))]
for i, (x0, p) in enumerate(fibers):
    for k in range(6):
        print(f"{i},{x0[0] + 1e-4*k*p[0]:.12g},{x0[1] + 1e-4*k*p[1]:.12g},{x0[2] + 1e-4*k*p[2]:.12g}")
PY
    cat > system/fiberSeedDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fiberSeedDict; }
cloud       fiberCloud;
method      csv;
csvCoeffs   { file "<constant>/fibers.csv"; diameter 7e-6; }
DICT
    runStep fiberSeed
) || fail "fibers"

# Run a copy of fibers/ with the freeSurface entry $2 and interpolation $3
runCopy()
{
    local dir=$1 fs=$2 interp=$3
    cp -r fibers "$dir"
    (
        cd "$dir" || exit 1
        p=constant/fiberCloudProperties
        foamDictionary -entry freeSurface -set "$fs" $p >/dev/null || fail "$dir: freeSurface"
        foamDictionary -entry flowProvider/frozenCoeffs/interpolation -set "$interp" $p >/dev/null \
            || fail "$dir: interpolation"
        runStep fiberFoam
    ) || fail "$dir"
}

runCopy none "{ model none; }" cellPoint
grep -q "in the gas phase (alpha.polymer < 0.5 in their cells)" none/log.fiberFoam \
    || fail "without the rule no segment reached the gas: the case does not test the rule"
echo "none: $(grep -o "[0-9]* segments of [0-9]* fibers in the gas phase" none/log.fiberFoam | tail -1) at the end"

for interp in cellPoint cellCentreGradient
do
    dir="projection-$interp"
    runCopy "$dir" "{ model alphaProjection; }" "$interp"
    if grep -q "gas phase" "$dir/log.fiberFoam"; then fail "$dir: segments in the gas with the rule on"; fi
    "$PYTHON" "$testDir/checkFreeSurface.py" "$dir" 3.5e-3 "$(/usr/bin/python3 -c 'print(2e-3/12)')" \
        || fail "$dir: checkFreeSurface.py"
done

# Bad input
expectFail()
{
    local dir=$1 what=$2; shift 2
    cp -r fibers "$dir"
    (
        cd "$dir" || exit 1
        "$@" >/dev/null || exit 1
        if fiberFoam > log.fiberFoam 2>&1; then fail "$dir: fiberFoam ran"; fi
        grep -q "$what" log.fiberFoam || { tail -20 log.fiberFoam; fail "$dir: no message '$what'"; }
        echo "$dir: stopped: $(grep -m1 -o "$what.*" log.fiberFoam | cut -c1-150)"
    ) || fail "$dir"
}
expectFail badTarget "Keyword alphaTarget in" \
    foamDictionary -entry freeSurface -set "{ model alphaProjection; alphaProjectionCoeffs { alphaTarget 0.5; } }" \
    constant/fiberCloudProperties
grep -q "FOAM FATAL IO ERROR" badTarget/log.fiberFoam || fail "badTarget: no FatalIOError"
expectFail badModel "Unknown freeSurface type alphaProjektion" \
    foamDictionary -entry freeSurface/model -set alphaProjektion constant/fiberCloudProperties
onePhase()
{
    mkdir -p ../onePhaseFlow && cp -r ../frozen/. ../onePhaseFlow/ \
        && foamDictionary -entry phases -remove ../onePhaseFlow/constant/transportProperties >/dev/null \
        && cat >> ../onePhaseFlow/constant/transportProperties <<'TP'
transportModel  Newtonian;
nu              1;
TP
    foamDictionary -entry flowProvider/frozenCoeffs/case -set '"../onePhaseFlow"' \
        constant/fiberCloudProperties >/dev/null
}
expectFail onePhase "has one phase" onePhase
grep -q "FOAM FATAL IO ERROR" onePhase/log.fiberFoam || fail "onePhase: no FatalIOError"
inGas()
{
    rm -rf 0/lagrangian && printf '9,%s,0,3e-4\n' 4.2e-3 4.3e-3 >> constant/fibers.csv && fiberSeed > log.fiberSeed 2>&1
}
expectFail inGas "cannot be brought back into the matrix" inGas
echo "freeSurface: passed"
