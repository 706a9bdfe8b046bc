#!/bin/bash
# The contact law's default eta comes from the flow: the matrix's viscosity
# at shearRateRef (BirdCarreau evaluated at 10 1/s), and in a two-phase
# flow the polymer (first) phase's rho1 nu1 at that rate, not the mixture
# and not the material rho (docs/core-contact.md "Defaults"). On the
# poiseuilleInterpolation channel (frozen provider, |gdot| <= 1 at the
# fibers, so the old default, the mean of the flow's eta on the fibers,
# is 3.5 times too large single phase, 25 % with a fiber in the air):
#   singlePhase: transportModel BirdCarreau (nu0 1e-3, nuInf 1e-6, k 2,
#                n 0.4), material rho 1000: eta = 1000 nu(10);
#   twoPhase:    water the same BirdCarreau with rho 900, air Newtonian
#                (alpha.water = 1 below y = 0; a fiber in the air):
#                eta = 900 nu(10).
# The log prints eta to 12 significant digits: the tolerance is 1e-9
# relative (the print rounds at 5e-13; the formula is the same).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh setFields foamDictionary fiberSeed fiberFoam
freshCase "$testDir/../poiseuilleInterpolation"
mix="$testDir/../interFoamMixture"

birdCarreau="transportModel BirdCarreau;
BirdCarreauCoeffs { nu0 1e-3; nuInf 1e-6; k 2; n 0.4; }"

for flow in singlePhase twoPhase
do
    cp -r channel "$flow"
    (
        cd "$flow" || exit 1
        mkdir -p 0
        "$PYTHON" ../setup.py mesh 11 . || exit 1
        runStep blockMesh
        "$PYTHON" ../setup.py U 11 . || exit 1
        sed -n '1,/^}/p' "$mix/transportProperties" > constant/transportProperties
        if [ "$flow" = singlePhase ]
        then
            echo "$birdCarreau" >> constant/transportProperties
        else
            printf 'phases (water air);\nwater { %s rho 900; }\nair { transportModel Newtonian; nu 1.48e-05; rho 1; }\nsigma 0.07;\n' \
                "$birdCarreau" >> constant/transportProperties
            cp "$mix/setFieldsDict" system/
            cp "$mix/alpha.water" 0/
            runStep setFields
        fi
    ) || fail "flow case $flow"

    dir="fibers-$flow"
    cp -r fibers "$dir"
    (
        cd "$dir" || exit 1
        "$PYTHON" ../setup.py rods > constant/fibers.csv || exit 1
        printf '2,%s,0.7,0\n' 1.2 1.3 >> constant/fibers.csv
        cp -r "../$flow/constant/polyMesh" constant/
        foamDictionary -entry flowProvider/frozenCoeffs/case -set "\"../$flow\"" \
            constant/fiberCloudProperties >/dev/null || exit 1
        foamDictionary -entry material/E -set 1e9 constant/fiberCloudProperties >/dev/null || exit 1
        cat >> constant/fiberCloudProperties <<'DICT'
contact { model excludedVolume; excludedVolumeCoeffs { shearRateRef 10; treatment implicit; } }
friction { model none; }
wall { model none; }
DICT
        foamDictionary -entry endTime -set 0.02 system/controlDict >/dev/null || exit 1
        foamDictionary -entry writeInterval -set 100 system/controlDict >/dev/null || exit 1
        runStep fiberSeed
        runStep fiberFoam
    ) || fail "fibers $flow"

    line=$(grep "the contact law uses" "$dir/log.fiberFoam") || fail "$flow: no contact viscosity line"
    echo "$flow: $line"
    "$PYTHON" - "$flow" "$line" <<'PY' || fail "$flow: contact eta"
import re, sys
flow, line = sys.argv[1:3]
rho = 1000.0 if flow == "singlePhase" else 900.0
nu = 1e-6 + (1e-3 - 1e-6) * (1 + (2 * 10.0) ** 2) ** ((0.4 - 1) / 2)
want = rho * nu
m = re.search(r"mean (\S+); the contact law uses (\S+) Pa s \((.*)\)", line)
mean, got, how = float(m.group(1)), float(m.group(2)), m.group(3)
print(f"contact eta {got:.6g} Pa s, want rho nu(10) = {want:.6g}; mean on the fibers {mean:.6g}")
ok = abs(got - want) <= 1e-9 * want
# The check discriminates: the old default (the mean) is far off
ok = ok and abs(mean - want) > 0.1 * want
ok = ok and "at shearRateRef" in how and "BirdCarreau" in how
ok = ok and (flow == "singlePhase" or "phase water" in how)
sys.exit(0 if ok else 1)
PY
done
echo "contactViscosity: passed"
