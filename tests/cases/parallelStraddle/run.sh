#!/bin/bash
# Fibers across the processor boundary (docs/parallel.md, stage 2), 2 ranks
# against serial (setup.py: 3-D simple shear, the persistent data path):
# - a fiber across the cut for its whole run, two fibers carried across it
#   (their owner changes at the writes) and one leaving through an outlet:
#   the reconstructed cloud at every write equals serial value by value
#   (compare.py: exact); coordinates, the barycentric coordinates of the
#   same point, within 1e-14 (a cell next to the cut sums its centre over
#   its faces in another order in the decomposed mesh: a last-bit
#   difference of the tet the point is expressed in, not of the point);
# - a restart of the parallel run from 2 s gives the same cloud at 3 and 4 s;
# - foamToVTK -parallel and fiberPostProcess -parallel read the decomposed
#   case (orientation.csv, psi.csv, lengths.csv as serial's within the
#   round-off of the sums over processors);
# - cyclic: x periodic, cut at y = 0; three fibers cross the cyclic (each on
#   one processor), one lies across the cut: equal to serial;
# - frozen: the plain case's fibers 0-2 in the same shear read from a frozen
#   flow case (cellPoint), which every processor reads whole: equal to serial;
# - stop: a fiber across the cut that meets the cyclic stops with a message.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam decomposePar reconstructPar mpirun \
    foamDictionary foamToVTK fiberPostProcess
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

# <variant>: the case in <variant>/serial (run) and <variant>/par (decomposed)
setupCase()
{
    "$PYTHON" "$testDir/setup.py" "$1/par" "$testDir/../fiberCases" "$1" \
        || fail "setup.py $1"
    (
        cd "$1/par" || exit 1
        runStep blockMesh
        runStep fiberSeed
        cp -r . ../serial
        runStep decomposePar
    ) || fail "the $1 case"
}

setupCase plain
(cd plain/serial && runStep fiberFoam) || fail "serial run"
(
    cd plain/par || exit 1
    par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "mpirun fiberFoam -parallel"; }
    grep -q "1 fibers across processors" log.fiberFoam \
        || fail "no start line with 1 fiber across processors"
    grep -q "time 4, fibers 4, segments 16" log.fiberFoam \
        || fail "the progress line does not count 4 fibers"
    runStep reconstructPar
) || fail "parallel run"
"$PYTHON" "$compare" --abs coordinates=1e-14 plain/serial plain/par 1 2 3 4 \
    || fail "parallel cloud differs from serial"
"$PYTHON" - plain/serial plain/par "$testDir/../fiberCases" <<'PY' || fail "the fibers did not cross"
import sys
sys.path.insert(0, sys.argv[3])
from fiberCases import readCloud
import numpy as np
for case in sys.argv[1:3]:
    c0, c4 = readCloud(case, "1"), readCloud(case, "4")
    for t, c in (("1", c0), ("4", c4)):
        x = {i: c["startHinge"][c["fiberId"] == i][:, 0] for i in (0, 1, 2)}
        print(f"{case} t = {t}: fiber 0 x {x[0].min():.3f}..{x[0].max():.3f},"
              f" fiber 1 {x[1].min():.3f}..{x[1].max():.3f},"
              f" fiber 2 {x[2].min():.3f}..{x[2].max():.3f}")
    x0, x4 = c0["startHinge"][:, 0], c4["startHinge"][:, 0]
    f0 = c4["startHinge"][c4["fiberId"] == 0][:, 0]
    f1a = c0["startHinge"][c0["fiberId"] == 1][:, 0]
    f1b = c4["startHinge"][c4["fiberId"] == 1][:, 0]
    f2b = c4["startHinge"][c4["fiberId"] == 2][:, 0]
    if not (f0.min() < 0 < f0.max() and f1a.max() < 0 < f1b.min() and f2b.max() < 0):
        sys.exit("the fibers are not where the test needs them")
PY

# Restart of the parallel run from 2 s
cp -r plain/par restart
(
    cd restart || exit 1
    rm -rf processor*/3 processor*/4 1 2 3 4
    foamDictionary -entry startTime -set 2 system/controlDict >/dev/null || exit 1
    par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "parallel restart"; }
    grep -q "restart state from" log.fiberFoam || fail "the restart read no state"
    runStep reconstructPar -time 3:4
) || fail "parallel restart"
"$PYTHON" "$compare" --abs coordinates=1e-14 plain/serial restart 3 4 \
    || fail "parallel restart differs from serial"

# The decomposed case's tools
(
    cd plain/par || exit 1
    par foamToVTK foamToVTK -time 4 || fail "foamToVTK -parallel"
    grep -q "NumberOfPoints='16'" VTK/lagrangian/fiberCloud/fiberCloud_400.vtp \
        || fail "foamToVTK -parallel: no cloud of 16 segments"
    par fiberPostProcess fiberPostProcess || { tail -20 log.fiberPostProcess 1>&2; fail "fiberPostProcess -parallel"; }
) || fail "parallel tools"
(cd plain/serial && runStep fiberPostProcess) || fail "serial fiberPostProcess"
# The weighted sums of fiberPostProcess are summed per processor, then over
# the processors: another order of the 16 terms, so a round-off difference
# bounded by 16 eps of the sum of their magnitudes (all of one sign or of
# size <= 1 here): 1e-14 relative to the row's largest magnitude
"$PYTHON" - plain/serial/postProcessing/fiberStatistics/4 plain/par/postProcessing/fiberStatistics/4 <<'PY' \
    || fail "fiberPostProcess -parallel differs from serial"
import csv, sys
worst = 0.0
for name in ("orientation.csv", "psi.csv", "lengths.csv"):
    a = list(csv.reader(open(f"{sys.argv[1]}/{name}")))
    b = list(csv.reader(open(f"{sys.argv[2]}/{name}")))
    if len(a) != len(b) or a[0] != b[0]:
        sys.exit(f"{name}: other rows or header")
    for ra, rb in zip(a[1:], b[1:]):
        va, vb = [], []
        for x, y in zip(ra, rb):
            try:
                va.append(float(x)); vb.append(float(y))
            except ValueError:
                if x != y:
                    sys.exit(f"{name}: {x} vs {y}")
        scale = max([abs(v) for v in va] + [1e-300])
        d = max([abs(x - y) for x, y in zip(va, vb)] + [0.0]) / scale
        worst = max(worst, d)
        if d > 1e-14:
            sys.exit(f"{name}: row {ra[0]} differs by {d:.3g} of its scale")
print(f"fiberPostProcess: serial and -parallel within {worst:.3g} of each row's scale")
PY

setupCase cyclic
(cd cyclic/serial && runStep fiberFoam) || fail "serial cyclic run"
(
    cd cyclic/par || exit 1
    par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "mpirun fiberFoam -parallel (cyclic)"; }
    runStep reconstructPar
) || fail "parallel cyclic run"
"$PYTHON" "$compare" --abs coordinates=1e-14 cyclic/serial cyclic/par 1 2 3 4 \
    || fail "parallel cyclic cloud differs from serial"

setupCase frozen
(cd frozen/flow && runStep blockMesh) || fail "the frozen flow case"
(cd frozen/serial && runStep fiberFoam) || fail "serial frozen run"
(
    cd frozen/par || exit 1
    par fiberFoam fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "mpirun fiberFoam -parallel (frozen)"; }
    grep -q "every processor reads the whole flow case" log.fiberFoam \
        || fail "the parallel run did not read the flow case whole"
    runStep reconstructPar
) || fail "parallel frozen run"
"$PYTHON" "$compare" --abs coordinates=1e-14 frozen/serial frozen/par 1 2 3 4 \
    || fail "parallel frozen cloud differs from serial"

setupCase stop
(
    cd stop/par || exit 1
    if par fiberFoam fiberFoam
    then
        fail "a fiber across processors ran into the cyclic"
    fi
    grep -q "Fiber 0 (across processors, solved by processor 0), segment [0-9]: in the step to time .* lies in no processor's cells: it meets a boundary patch" \
        log.fiberFoam || { tail -30 log.fiberFoam 1>&2; fail "no message naming the fiber across processors at the cyclic"; }
) || fail "stop at the cyclic"
echo "parallelStraddle: passed"
