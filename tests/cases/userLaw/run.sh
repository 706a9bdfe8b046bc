#!/bin/bash
# A breakage law added as nothing but a folder, in the user's own library:
# tests/cases/userLaw/fixedAngle is built with wmake into the run directory
# and loaded with libs in controlDict; nothing in fiberCloud knows it. It
# must cut the same hinges as criticalAngle set to the same angle: the two
# runs' clouds are compared byte for byte (setup.py).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools wmake blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"

# The user library: built from a copy (wmake writes Make/<platform> beside
# the sources), into the run directory
cp -r "$testDir/fixedAngle" "$runDir/fixedAngleSrc"
export FOAM_USER_LIBBIN="$runDir/lib"
export LD_LIBRARY_PATH="$FOAM_USER_LIBBIN:$LD_LIBRARY_PATH"
(cd "$runDir/fixedAngleSrc" && wmake libso) >"$runDir/log.wmake" 2>&1 \
    || { tail -30 "$runDir/log.wmake"; fail "building the user library"; }

"$PYTHON" "$testDir/setup.py" "$runDir" "$testDir/../fiberCases" || fail "setup.py"
for c in criticalAngle fixedAngle
do
    cd "$runDir/$c" || fail "no case $c"
    runStep blockMesh
    runStep fiberSeed
    runStep fiberFoam
    grep -q "broken hinges [1-9]" log.fiberFoam || fail "$c: no broken hinge"
done
grep -q "breakage: fixedAngle" "$runDir/fixedAngle/log.fiberFoam" \
    || fail "fixedAngle: the user law was not selected"

# Every written time's cloud, byte for byte (the state file too)
cd "$runDir" || fail "no run directory"
n=0
for f in $(cd criticalAngle && find . -path "*lagrangian*" -type f | sort)
do
    cmp -s "criticalAngle/$f" "fixedAngle/$f" || fail "$f differs between the two laws"
    n=$((n + 1))
done
[ "$n" -gt 20 ] || fail "only $n cloud files compared"
echo "userLaw: $n cloud files identical; passed"
