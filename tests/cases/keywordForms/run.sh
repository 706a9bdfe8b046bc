#!/bin/bash
# The dictionary forms of earlier releases still work and mean the same:
# the poiseuilleInterpolation channel (11 cells) and rods, run once with
#   old: interpolation cellCentreGradient;   integrator { solver banded; residualTol 1e-9; }
#   new: interpolation { model cellCentreGradient; }
#        integrator { adamsBashforth2Coeffs { solver banded; residualTol 1e-9; } }
# The written clouds must be identical byte for byte, the old form's log
# must name the new place, and an unknown model in the new form must stop.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary fiberSeed fiberFoam
src="$testDir/../poiseuilleInterpolation"
rm -rf "$runDir" && mkdir -p "$runDir" && cd "$runDir" || fail "no run directory"

cp -r "$src/channel" channel
(
    cd channel || exit 1
    mkdir -p 0
    "$PYTHON" "$src/setup.py" mesh 11 . || fail "setup.py mesh"
    runStep blockMesh
    "$PYTHON" "$src/setup.py" U 11 . || fail "setup.py U"
) || fail "channel"

setEntry()
{
    foamDictionary -entry "$1" -set "$2" constant/fiberCloudProperties >/dev/null \
        || fail "$PWD: $1"
}

for form in old new bad
do
    cp -r "$src/fibers" "$form"
    (
        cd "$form" || exit 1
        cp -r ../channel/constant/polyMesh constant/
        "$PYTHON" "$src/setup.py" rods > constant/fibers.csv || fail "setup.py rods"
        setEntry flowProvider/frozenCoeffs/case '"../channel"'
        for e in "endTime 0.5" "writeControl timeStep" "writeInterval 10"
        do
            foamDictionary -entry "${e%% *}" -set "${e#* }" system/controlDict \
                >/dev/null || fail "controlDict ${e%% *}"
        done
        case "$form" in
        old)
            setEntry flowProvider/frozenCoeffs/interpolation cellCentreGradient
            setEntry integrator "{ model adamsBashforth2; solver banded; residualTol 1e-9; }"
            ;;
        new)
            setEntry flowProvider/frozenCoeffs/interpolation "{ model cellCentreGradient; }"
            setEntry integrator "{ model adamsBashforth2; adamsBashforth2Coeffs { solver banded; residualTol 1e-9; } }"
            ;;
        bad)
            setEntry flowProvider/frozenCoeffs/interpolation "{ model cellCentroid; }"
            ;;
        esac
        runStep fiberSeed
        if [ "$form" = bad ]
        then
            fiberFoam > log.fiberFoam 2>&1 && fail "an unknown interpolation model ran"
            grep -q "Unknown interpolation type cellCentroid" log.fiberFoam \
                || { tail -20 log.fiberFoam; fail "no message for the unknown interpolation model"; }
        else
            runStep fiberFoam
            grep -q "interpolation cellCentreGradient" log.fiberFoam || fail "$form: interpolation"
            grep -q "solver banded, residualTol 1e-09" log.fiberFoam || fail "$form: solver"
        fi
    ) || fail "$form"
done
grep -q "integrator/solver: write it in adamsBashforth2Coeffs" old/log.fiberFoam \
    || fail "old form: no note on the new place"

n=0
for f in $(cd old && find . -path "*lagrangian*" -type f | sort)
do
    cmp -s "old/$f" "new/$f" || fail "$f differs between the old and the new form"
    n=$((n + 1))
done
[ "$n" -gt 10 ] || fail "only $n cloud files compared"
echo "keywordForms: $n cloud files identical; passed"
