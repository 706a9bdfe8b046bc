#!/bin/bash
# Contacts across the processor cut (docs/parallel.md, stage 3), 2 ranks
# against serial (setup.py: 3-D simple shear, 64 fibers of 8 segments at
# 4.5 %, excludedVolume implicit with coulomb friction, wallPlanes walls, z
# cyclic, outlets at the x ends, cut at y = 0): the reconstructed cloud at
# every write
# equals serial value by value (compare.py: exact); coordinates, the
# barycentric coordinates of the same point, within 1e-14 (a cell next to
# the cut sums its centre over its faces in another order in the decomposed
# mesh: tests/cases/parallelStraddle). The log must show
# contacts across the processors (the pair-steps of pairs with segments on
# two processors), a fiber across processors (stage 2) and wall contacts,
# and the same counts of contacts as the serial log. Without the halo (test
# hook FIBERFOAM_NO_HALO=1) the cloud differs from serial. A restart of the
# parallel run from 0.5 s gives the serial cloud at 0.75 and 1 s.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam decomposePar reconstructPar mpirun \
    foamDictionary
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
compare="$testDir/../parallelJefferyOrbit/compare.py"
rm -rf "$runDir" && mkdir -p "$runDir"
cd "$runDir" || fail "no run directory"

par()  # <log name> <command...>: mpirun on 2 ranks, output in log.<name>
{
    local log="log.$1"
    shift
    mpirun --oversubscribe -np 2 "$@" -parallel >"$log" 2>&1
}

"$PYTHON" "$testDir/setup.py" par "$testDir/../fiberCases" || fail "setup.py"
(
    cd par || exit 1
    runStep blockMesh
    runStep fiberSeed
    cp -r . ../serial
    runStep decomposePar
) || fail "the case"
(cd serial && runStep fiberFoam) || fail "serial run"
(
    cd par || exit 1
    par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "mpirun fiberFoam -parallel"; }
    runStep reconstructPar
) || fail "parallel run"
log=par/log.fiberFoam
grep -Eq ", [1-9][0-9]* fibers across processors" "$log" \
    || fail "no fiber across processors at the start"
cross=$(sed -n 's/.*contacts across processors: \([0-9]*\) pair-steps.*/\1/p' "$log" | paste -sd+ - | bc)
echo "pair-steps across processors: $cross"
[ "${cross:-0}" -gt 0 ] || fail "no contact across the processors"
grep -q "(+ [1-9][0-9]* wall)" "$log" || fail "no wall contact in the progress log"
# The serial and parallel progress lines count the same contacts
counts()  # <log>: time, segment pairs, fiber pairs and wall contacts
{
    sed -n 's/^fiberCloud fiberCloud: \(time [^,]*\), .*\(contacts .* wall)\).*/\1 \2/p' "$1"
}
counts serial/log.fiberFoam >counts.serial
counts "$log" >counts.par
[ "$(wc -l <counts.serial)" -eq 4 ] || fail "no contact counts in the serial log"
diff counts.serial counts.par || fail "the contact counts differ from serial"
"$PYTHON" "$compare" --abs coordinates=1e-14 \
    serial par 0.25 0.5 0.75 1 || fail "parallel cloud differs from serial"

# Negative check: without the halo (test hook) the pairs across the cut are
# missed, and the cloud at 0.25 s must differ from serial
cp -r par nohalo
(
    cd nohalo || exit 1
    rm -rf processor*/0.* processor*/1 0.* 1
    foamDictionary -entry endTime -set 0.25 system/controlDict >/dev/null || exit 1
    FIBERFOAM_NO_HALO=1 par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; exit 1; }
    grep -q "FIBERFOAM_NO_HALO=1" log.fiberFoam || exit 1
    runStep reconstructPar
) || fail "the run without halo"
if "$PYTHON" "$compare" --abs coordinates=1e-14 \
    serial nohalo 0.25 >log.nohalo 2>&1
then
    fail "the run without halo equals serial: the test cannot see a missing halo"
fi
echo "without halo: $(tail -1 log.nohalo)"

# Restart of the parallel run from 0.5 s
cp -r par restart
(
    cd restart || exit 1
    rm -rf processor*/0.75 processor*/1 0.25 0.5 0.75 1
    foamDictionary -entry startTime -set 0.5 system/controlDict >/dev/null || exit 1
    par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "parallel restart"; }
    grep -q "restart state from" log.fiberFoam || fail "the restart read no state"
    runStep reconstructPar -time 0.75:1
) || fail "parallel restart"
"$PYTHON" "$compare" --abs coordinates=1e-14 \
    serial restart 0.75 1 \
    || fail "parallel restart differs from serial"
echo "parallelContact: passed"
