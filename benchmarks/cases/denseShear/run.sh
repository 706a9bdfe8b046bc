#!/bin/bash
#------------------------------------------------------------------------------
# fiberFoam dense-contact benchmark (issue 11, section 3): Folgar's shear
# cell at 16 % (setup.py: 754 x 16 nylon segments, packing grow, x cyclic,
# walls in y and z, beadChain, AB2, implicit bending, excludedVolume
# defaults, coulomb mu 0.5), one core. For each contact treatment (explicit:
# the forces of the step's start; implicit: docs/core-contact.md) a scan of
# gdot dt, each run to strain FIBERFOAM_BENCH_STRAIN (default 1) from the
# same seeded state. A run is stable if the guard saw no per-step violation
# (velocity bound, centre jump, overlap bound: guard { stop false; } turns
# them into warnings, counted here) and no solve failed. Prints a JSON line
# per run (wall s per unit strain, segment-steps/s, overlap, contacts) and
# one summary line per treatment: the largest stable gdot dt and its
# wall_s_per_unit_strain.
#   run.sh runDir [name filter regex]
# Environment: FIBERFOAM_BENCH_STRAIN (1), FIBERFOAM_BENCH_EXPLICIT
# ("2.5e-4 5e-4 1e-3"), FIBERFOAM_BENCH_IMPLICIT ("5e-3 1e-2 2e-2 4e-2").
# A run is stopped at its first per-step guard violation.
# FIBERFOAM_BENCH_SCALING ("754 7540"): fiber counts of the cost-per-segment-
# step runs (x 16 segments; 62500 gives 1e6 segments, about 10 min more).
# FIBERFOAM_BENCH_NEIGHBOUR ("2.5e-3 1e-2"): gdot dt of the neighbour-list
# runs (implicit, to FIBERFOAM_BENCH_STRAIN, profile on), each with three
# variants from the same seeded state: skin 0.5 a with a rebuild on every
# wrap through the cyclic face (as before; benchmark hook
# FIBERFOAM_NEIGHBOUR_NOUNWRAP=1), skin 0.5 a with the wraps taken out, and
# skin auto (docs/core-contact.md section 10): list builds per unit strain
# and the contacts phase's CPU s per step.
#------------------------------------------------------------------------------
here="$(cd "${0%/*}" && pwd)" || exit 1
runDir="$1"
filter="${2:-.}"
echo "denseShear" | grep -Eq -- "$filter" || exit 0
strain="${FIBERFOAM_BENCH_STRAIN:-1}"
explicitScan="${FIBERFOAM_BENCH_EXPLICIT:-2.5e-4 5e-4 1e-3}"
implicitScan="${FIBERFOAM_BENCH_IMPLICIT:-5e-3 1e-2 2e-2 4e-2}"
scaling="${FIBERFOAM_BENCH_SCALING:-754 7540}"
neighbourScan="${FIBERFOAM_BENCH_NEIGHBOUR:-2.5e-3 1e-2}"
PYTHON=/usr/bin/python3
lib="$here/../../../tests/cases/fiberCases"

fail()
{
    echo "denseShear: $*" >&2
    exit 1
}

rm -rf "$runDir"
mkdir -p "$runDir" || exit 1
cd "$runDir" || exit 1
"$PYTHON" "$here/setup.py" seed seeded "$lib" || fail "setup.py seed"
(cd seeded && blockMesh >log.blockMesh 2>&1) || fail "blockMesh (seeded/log.blockMesh)"
(cd seeded && fiberSeed >log.fiberSeed 2>&1) || fail "fiberSeed (seeded/log.fiberSeed)"

for treatment in explicit implicit
do
    scan="$explicitScan"
    [ "$treatment" = implicit ] && scan="$implicitScan"
    for gdt in $scan
    do
        dir="$treatment-$gdt"
        cp -r seeded "$dir" || exit 1
        "$PYTHON" "$here/setup.py" run "$dir" "$treatment" "$gdt" "$strain" \
            || fail "setup.py run $dir"
        # A run that became unstable crawls on through garbage at a tenth of
        # the rate: stop it at the first per-step guard violation
        (
            cd "$dir" || exit 1
            fiberFoam >log.fiberFoam 2>&1 &
            pid=$!
            while kill -0 "$pid" 2>/dev/null
            do
                if grep "Cloud [^ ]* ([0-9]*): " log.fiberFoam \
                    | grep -qv "exceeds the explicit limit"
                then
                    kill "$pid"
                    echo "stopped at the first per-step guard violation" >>log.fiberFoam
                fi
                sleep 2
            done
            wait "$pid"
            echo "$?" >rc
        )
        "$PYTHON" "$here/parse.py" "$dir" "$treatment" "$gdt" "$strain" \
            || fail "parse.py $dir"
    done
done
if [ -f results.jsonl ]
then
    "$PYTHON" "$here/parse.py" --summary . || fail "parse.py --summary"
fi

# Neighbour list: builds and contact cost of the skin variants
a="$("$PYTHON" -c 'print(0.4e-3 / 2 * 0.5)')"
for gdt in $neighbourScan
do
    for variant in wrapRebuild fixed auto
    do
        dir="neighbour-$variant-$gdt"
        cp -r seeded "$dir" || exit 1
        skin="$a"
        [ "$variant" = auto ] && skin=auto
        "$PYTHON" "$here/setup.py" run "$dir" implicit "$gdt" "$strain" "$skin" \
            || fail "setup.py run $dir"
        hook=0
        [ "$variant" = wrapRebuild ] && hook=1
        (cd "$dir" && FIBERFOAM_NEIGHBOUR_NOUNWRAP=$hook fiberFoam >log.fiberFoam 2>&1) \
            || fail "fiberFoam ($dir/log.fiberFoam)"
        "$PYTHON" "$here/parse.py" --neighbour "$dir" "$variant" "$gdt" "$strain" \
            || fail "parse.py --neighbour $dir"
    done
done

# Cost per segment-step with contacts (implicit, gdot dt 0.01, 16 %) for
# larger cells of the same fibers: 10 steps, the median clock per step of
# the progress lines after the first (neighbour-list build) step
for n in $scaling
do
    dir="scaling-$n"
    "$PYTHON" "$here/setup.py" seed "$dir" "$lib" "$n" || fail "setup.py seed $n"
    (cd "$dir" && blockMesh >log.blockMesh 2>&1) || fail "blockMesh ($dir)"
    (cd "$dir" && fiberSeed >log.fiberSeed 2>&1) || fail "fiberSeed ($dir/log.fiberSeed)"
    "$PYTHON" "$here/setup.py" run "$dir" implicit 1e-2 0.1 || fail "setup.py run $dir"
    (cd "$dir" && fiberFoam >log.fiberFoam 2>&1) || fail "fiberFoam ($dir/log.fiberFoam)"
    "$PYTHON" "$here/parse.py" --scaling "$dir" || fail "parse.py --scaling $dir"
done
