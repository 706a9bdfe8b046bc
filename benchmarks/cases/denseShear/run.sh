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
# FIBERFOAM_BENCH_SCALING ("625 6250"): fiber counts of the cost-per-segment-
# step runs (x 16 segments: 1e4 and 1e5; 62500 gives 1e6 segments, about
# 5 min more and 4.7 GiB), the same fibers at 16 % in a box grown with the
# count; profile on, peak RSS, and a summary line: the largest over the
# smallest CPU s per segment-step (O(N) if within 1.5).
# FIBERFOAM_BENCH_NEIGHBOUR ("2.5e-3 1e-2"): gdot dt of the neighbour-list
# runs (implicit, to FIBERFOAM_BENCH_STRAIN, profile on), each with four
# variants from the same seeded state:
#   wrapRebuild: skin 0.5 a, the plain rebuild test and a rebuild on every
#     wrap through the cyclic face (the old behaviour; benchmark hooks
#     FIBERFOAM_NEIGHBOUR_NOUNWRAP=1 FIBERFOAM_NEIGHBOUR_NOAFFINE=1);
#   plainAuto: skin auto with the plain test (NOAFFINE=1);
#   fixed: skin 0.5 a, the affine test (the default test);
#   auto: skin auto, the affine test (the default);
# list builds per unit strain and the contacts phase's CPU s per step.
# FIBERFOAM_BENCH_SKINS ("0.25 0.5 1 2 4"): the skin scan (units of a,
# affine test) at the same gdot dt, for the cost rule's beta
# (docs/core-contact.md section 10); the auto runs report the skins the
# rule chose (a second run with FIBERFOAM_NEIGHBOUR_DUMP every 10 steps).
#------------------------------------------------------------------------------
here="$(cd "${0%/*}" && pwd)" || exit 1
runDir="$1"
filter="${2:-.}"
echo "denseShear" | grep -Eq -- "$filter" || exit 0
strain="${FIBERFOAM_BENCH_STRAIN:-1}"
explicitScan="${FIBERFOAM_BENCH_EXPLICIT:-2.5e-4 5e-4 1e-3}"
implicitScan="${FIBERFOAM_BENCH_IMPLICIT:-5e-3 1e-2 2e-2 4e-2}"
scaling="${FIBERFOAM_BENCH_SCALING:-625 6250}"
skins="${FIBERFOAM_BENCH_SKINS:-0.25 0.5 1 2 4}"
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

# Neighbour list: builds and contact cost of the skin variants, and the
# skin scan
a="$("$PYTHON" -c 'print(0.4e-3 / 2 * 0.5)')"
for gdt in $neighbourScan
do
    variants="wrapRebuild plainAuto fixed auto"
    for k in $skins
    do
        variants="$variants skin$k"
    done
    for variant in $variants
    do
        dir="neighbour-$variant-$gdt"
        cp -r seeded "$dir" || exit 1
        case "$variant" in
            wrapRebuild|fixed) skin="$a" ;;
            plainAuto|auto) skin=auto ;;
            *) skin="$("$PYTHON" -c "print(${variant#skin} * 0.4e-3 / 2)")" ;;
        esac
        "$PYTHON" "$here/setup.py" run "$dir" implicit "$gdt" "$strain" "$skin" \
            || fail "setup.py run $dir"
        unwrapHook=0
        affineHook=0
        [ "$variant" = wrapRebuild ] && unwrapHook=1
        case "$variant" in wrapRebuild|plainAuto) affineHook=1 ;; esac
        # skin auto: a second run of the same case with the dump hook gives
        # the skins the rule chose (the dumps would count in the timing)
        runs="$dir"
        if [ "$skin" = auto ]
        then
            cp -r "$dir" "$dir-skins" || exit 1
            runs="$dir $dir-skins"
        fi
        for run in $runs
        do
            dump=
            [ "$run" = "$dir-skins" ] && dump="10 skins"
            (
                cd "$run" && FIBERFOAM_NEIGHBOUR_NOUNWRAP=$unwrapHook \
                    FIBERFOAM_NEIGHBOUR_NOAFFINE=$affineHook \
                    FIBERFOAM_NEIGHBOUR_DUMP="$dump" fiberFoam >log.fiberFoam 2>&1
            ) || fail "fiberFoam ($run/log.fiberFoam)"
        done
        "$PYTHON" "$here/parse.py" --neighbour "$dir" "$variant" "$gdt" "$strain" \
            || fail "parse.py --neighbour $dir"
    done
done

# Cost per segment-step with contacts (implicit, gdot dt 0.01, 16 %) for
# larger cells of the same fibers: 10 steps, profile on; the CPU s per step
# of the profile (its first step builds the list, as every few steps do)
[ -x /usr/bin/time ] || fail "/usr/bin/time (GNU time) is needed for the peak RSS"
for n in $scaling
do
    dir="scaling-$n"
    "$PYTHON" "$here/setup.py" seed "$dir" "$lib" "$n" || fail "setup.py seed $n"
    (cd "$dir" && blockMesh >log.blockMesh 2>&1) || fail "blockMesh ($dir)"
    (cd "$dir" && fiberSeed >log.fiberSeed 2>&1) || fail "fiberSeed ($dir/log.fiberSeed)"
    "$PYTHON" "$here/setup.py" run "$dir" implicit 1e-2 0.1 auto || fail "setup.py run $dir"
    (
        cd "$dir" && /usr/bin/time -f "peakRSS_kB %M" -o rss.txt \
            fiberFoam >log.fiberFoam 2>&1
    ) || fail "fiberFoam ($dir/log.fiberFoam)"
    "$PYTHON" "$here/parse.py" --scaling "$dir" || fail "parse.py --scaling $dir"
done
if [ -f scaling.jsonl ]
then
    "$PYTHON" "$here/parse.py" --scalingSummary . || fail "parse.py --scalingSummary"
fi
