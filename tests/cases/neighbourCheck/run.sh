#!/bin/bash
# No missed contacts (issue 11, section 3): a dense run (60 x 16 nylon
# segments at 16 %, cyclic in x and z, walls in y, implicit contacts at
# gdot dt = 0.01, skin auto) saves the segments and the Verlet list's pairs
# inside the cut-off every 7 steps; check.py compares each with an O(N^2)
# brute-force search over all periodic images. The same run with the fixed
# skin 0.5 a must end bit for bit where skin auto ends (pairs sorted by
# (i, j): the skin changes the cost, never the forces); skin auto reuses
# the list relative to the fitted linear flow (the default), the fixed-skin
# run takes the plain displacement test. Negative check: a
# frozen list (never rebuilt, test hook) must miss pairs.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
cd "$runDir" || fail "no run directory"
"$PYTHON" "$testDir/setup.py" seeded "$testDir/../fiberCases" auto 1 || fail "setup.py"
(cd seeded && runStep blockMesh && runStep fiberSeed) || fail "seeding"

runCase()
{
    local name="$1" skin="$2" strain="$3"
    cp -r seeded "$name" || fail "copy $name"
    "$PYTHON" "$testDir/setup.py" "$name" "$testDir/../fiberCases" "$skin" "$strain" \
        || fail "setup.py $name"
    (cd "$name" && FIBERFOAM_NEIGHBOUR_DUMP="7 dump" runStep fiberFoam) \
        || fail "fiberFoam $name"
}

runCase auto auto 1
"$PYTHON" "$testDir/check.py" auto/dump || fail "check.py (skin auto)"

# (the reference run also takes the plain rebuild test, without the affine
# flow: the list's history must not reach the fields either)
export FIBERFOAM_NEIGHBOUR_NOAFFINE=1
runCase fixed 1e-4 1
unset FIBERFOAM_NEIGHBOUR_NOAFFINE
"$PYTHON" - <<'PYEOF' || fail "skin auto and skin 0.5 a end differently"
import filecmp, glob, sys
a = sorted(glob.glob("auto/2/lagrangian/fiberCloud/*"))
b = sorted(glob.glob("fixed/2/lagrangian/fiberCloud/*"))
names = [p.split("/")[-1] for p in a]
if not a or names != [p.split("/")[-1] for p in b]:
    sys.exit(f"no matching end-time fields: {a} {b}")
diff = [n for n, x, y in zip(names, a, b) if not filecmp.cmp(x, y, shallow=False)]
print(f"{len(names)} end-time fields, differing: {diff}")
sys.exit(1 if diff else 0)
PYEOF
grep -h "neighbour-list builds" auto/log.fiberFoam fixed/log.fiberFoam | tail -1

export FIBERFOAM_NEIGHBOUR_FREEZE=1
runCase frozen 1e-4 0.5
"$PYTHON" "$testDir/check.py" frozen/dump --expect-missed || fail "check.py (frozen list)"
echo "neighbourCheck: passed"
