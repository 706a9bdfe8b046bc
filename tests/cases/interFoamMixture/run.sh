#!/bin/bash
# flowProvider frozen on an interFoam-style two-phase case: the
# poiseuilleInterpolation channel (N 11) with constant/transportProperties
# of two phases (water: nu 1e-6, rho 1000; air: nu 1.48e-5, rho 1) and
# alpha.water = 1 below y = 0 (setFields). The viscosity must be
# incompressibleTwoPhaseMixture's mu = alpha rho1 nu1 + (1 - alpha) rho2 nu2,
# i.e. rho_k nu_k in each phase, whatever the cloud's material rho (1000
# here, which would give 1.48e-2 Pa s in the air). Two rods, one in each
# phase, and a fiber of 3 segments in the air are moved for 1 s (the run
# must work with a two-phase eta), written at 0.5 and 1: the 4 segments of
# the 2 fibers in the air (alpha.water < 0.5) move as tracers of the gas,
# which the cloud must warn about once (at 0.5) and count after that (at 1).
# The same for the live provider inside interFoam and for timeSeries on
# that interFoam run's written times (docs/model.md "Fibers in the gas
# phase").
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh setFields foamDictionary fiberSeed fiberFoam

# The gas-phase warning in log $1: once, at the first write (time $2),
# with the counts and the field; the count in the log at the later write
# (time $3)
checkGas()
{
    local log=$1 first=$2 later=$3 what="4 segments of 2 fibers in the gas phase"
    local n
    n=$(grep -cF "in the gas phase (alpha.water < 0.5 in their cells)" "$log")
    [ "$n" -eq 1 ] || fail "$log: $n gas-phase warnings, not 1"
    grep -qF "Cloud fiberCloud, time $first: $what (alpha.water < 0.5 in their cells). They move as tracers of the gas velocity, with no gravity and no inertia" "$log" \
        || { grep -F "gas phase" "$log"; fail "$log: no warning of $what at time $first"; }
    grep -qF 'docs/model.md "Fibers in the gas phase"' "$log" || fail "$log: the warning names no docs section"
    grep -B3 -F "time $first: $what" "$log" | grep -qF "FOAM Warning" || fail "$log: the gas-phase message is no FOAM Warning"
    grep -qF "fiberCloud fiberCloud, time $later: $what (alpha.water < 0.5), moving as tracers of the gas" "$log" \
        || { grep -F "gas phase" "$log"; fail "$log: no count of $what at time $later"; }
    echo "$log: $(grep -oF "time $first: $what (alpha.water < 0.5 in their cells)" "$log"); $(grep -oF "time $later: $what" "$log")"
}
freshCase "$testDir/../poiseuilleInterpolation"
cp "$testDir/transportProperties" "$testDir/setFieldsDict" "$testDir/alpha.water" .

cp -r channel twoPhase
(
    cd twoPhase || exit 1
    mkdir -p 0
    "$PYTHON" ../setup.py mesh 11 . || fail "setup.py mesh"
    runStep blockMesh
    "$PYTHON" ../setup.py U 11 . || fail "setup.py U"
    cp ../transportProperties constant/
    cp ../setFieldsDict system/
    cp ../alpha.water 0/
    runStep setFields
) || fail "twoPhase"

dir=fibers
(
    cd "$dir" || exit 1
    cp -r ../twoPhase/constant/polyMesh constant/
    "$PYTHON" ../setup.py rods > constant/fibers.csv || fail "setup.py rods"
    # A fiber of 3 segments in the air (y = 0.7), rods at y = +-0.5
    printf '2,%s,0.7,0\n' 1.2 1.3 1.4 1.5 >> constant/fibers.csv
    foamDictionary -entry flowProvider/frozenCoeffs/case -set '"../twoPhase"' \
        constant/fiberCloudProperties >/dev/null || fail "case"
    # E 1e9 (the template's 1e12 is rigid in water): in the air (eta 1.5e-5
    # Pa s) the 3-segment fiber's hinges would relax 2.7e12 times faster
    # than the shear, beyond the guard's 1e10 (docs/model.md "Summary for a
    # start-up check"); at 1e9 it is 2.7e9, and still rigid (largest
    # hinge angle 5e-12 rad)
    foamDictionary -entry material/E -set 1e9 constant/fiberCloudProperties \
        >/dev/null || fail "material/E"
    foamDictionary -entry endTime -set 1 system/controlDict >/dev/null || fail "endTime"
    foamDictionary -entry writeInterval -set 0.5 system/controlDict >/dev/null || fail "writeInterval"
    runStep fiberSeed
    runStep fiberFoam
) || fail "$dir"
checkGas fibers/log.fiberFoam 0.5 1

line=$(grep "two-phase mixture mu" fibers/log.fiberFoam) \
    || fail "frozen did not report a two-phase mixture viscosity"
echo "$line"
"$PYTHON" - "$line" <<'PY' || fail "eta range"
import re, sys
lo, hi = (float(v) for v in re.search(r"eta (\S+) \.\. (\S+) Pa s", sys.argv[1]).groups())
want = (1*1.48e-5, 1000*1e-6)       # rho_air nu_air, rho_water nu_water
print(f"eta in the air {lo:.6g} (rho2 nu2 {want[0]:g}), in the water {hi:.6g} (rho1 nu1 {want[1]:g})")
# alpha is exactly 0 or 1 in every cell: mu is rho_k nu_k to roundoff
# (the log prints 6 digits)
ok = abs(lo/want[0] - 1) < 1e-5 and abs(hi/want[1] - 1) < 1e-5
sys.exit(0 if ok else 1)
PY
# The same case inside interFoam: the fiberCloud function object with
# flowProvider live must find the solver's incompressibleTwoPhaseMixture
# (eta = rho_k nu_k in the phases, not material rho x nu) and advance the
# rods over 10 solver steps, writing them at the end time
requireTools interFoam
cp -r twoPhase live-case
(
    cd live-case || exit 1
    cp "$testDir/live/p_rgh" 0/
    cp "$testDir/live/g" "$testDir/live/turbulenceProperties" constant/
    cp "$testDir/live/fvSchemes" "$testDir/live/fvSolution" system/
    for e in "application interFoam" "endTime 0.01" "deltaT 0.001" \
             "writeControl runTime" "writeInterval 0.005" "maxCo 1" "maxAlphaCo 1"
    do
        foamDictionary -entry "${e%% *}" -set "${e#* }" system/controlDict >/dev/null \
            || fail "controlDict ${e%% *}"
    done
    cat "$testDir/../functionObject/functions" >> system/controlDict
    cp ../fibers/system/fiberSeedDict system/
    cp ../fibers/constant/fiberCloudProperties ../fibers/constant/fibers.csv constant/
    foamDictionary -entry flowProvider -set "{ model live; liveCoeffs { interpolation cellCentreGradient; } }" \
        constant/fiberCloudProperties >/dev/null || fail "flowProvider live"
    runStep fiberSeed
    runStep interFoam
    grep -q "flowProvider live: eta 1.48e-05 .. 0.001 Pa s (two-phase mixture mu)" log.interFoam \
        || { grep "flowProvider live" log.interFoam; fail "interFoam: live did not report the mixture eta 1.48e-05 .. 0.001"; }
    [ -f 0.01/lagrangian/fiberCloud/positions ] || fail "interFoam: no fibers written at 0.01"
) || fail "live-case"
checkGas live-case/log.interFoam 0.005 0.01

# timeSeries on the interFoam run's written times 0, 0.005, 0.01 (alpha of
# the later time of each bracket)
cp -r fibers series
(
    cd series || exit 1
    rm -rf 0.5 1 postProcessing log.*
    p=constant/fiberCloudProperties
    foamDictionary -entry flowProvider -set "{ model timeSeries; timeSeriesCoeffs { case \"../live-case\"; } }" \
        $p >/dev/null || fail "flowProvider timeSeries"
    for e in "endTime 0.01" "deltaT 0.001" "writeInterval 0.005"
    do
        foamDictionary -entry "${e%% *}" -set "${e#* }" system/controlDict >/dev/null \
            || fail "controlDict ${e%% *}"
    done
    runStep fiberFoam
    grep -q "3 times 0 .. 0.01" log.fiberFoam || fail "timeSeries: not the interFoam run's 3 times"
) || fail "series"
checkGas series/log.fiberFoam 0.005 0.01
echo "interFoamMixture: passed"
