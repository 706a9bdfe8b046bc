#!/bin/bash
# Issue 9's pitzDaily scene: OpenFOAM's own simpleFoam pitzDaily tutorial
# (laminar, BirdCarreau, half resolution: flow.sh) with 300 flexible fibers
# and every sub-model a gate scene needs at once: a one-cell-thick mesh,
# excludedVolume contacts, Coulomb friction, wallPatches walls, implicit
# bending, AB2 and criticalAngle breakage (fibers.sh).
#  1. The user's deltaT 1e-5 s (which blew up: 3e5 m/s fragments) breaks
#     the contact limits (stiffness 5.0e-6 s, displacement per step 3.7e-6
#     s): fiberFoam stops at the start with the limit and a deltaT that
#     works, and writes nothing.
#  2. At that deltaT (2.5e-6 s) the scene runs 2000 steps to the end, and
#     check.py checks its invariants at every write: directions in the
#     plane, closed chains, conserved length, fiber count = seeded + cuts,
#     speeds bounded by the flow, no crossings, cuts past theta_crit.
. "$(dirname "$0")/../caseFunctions.sh" "$1"
. "$testDir/flow.sh"
. "$testDir/fibers.sh"

requireTools blockMesh simpleFoam topoSet foamDictionary fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir"
flowCase "$runDir/flow"

fiberCase "$runDir/tooLarge" "$runDir/flow" 1e-5 0.0002 10
cd "$runDir/tooLarge" || fail "no case tooLarge"
runStep topoSet
runStep fiberSeed
if fiberFoam >log.fiberFoam 2>&1
then
    fail "fiberFoam ran at deltaT 1e-5 s, beyond the contact stiffness limit (log: $PWD/log.fiberFoam)"
fi
grep -qE "exceeds the explicit limit .* of the contact (stiffness|displacement per step)" log.fiberFoam \
    || fail "no contact limit named (log: $PWD/log.fiberFoam)"
grep -q "Use deltaT <=" log.fiberFoam || fail "no deltaT that works suggested"
[ -z "$(foamListTimes -noZero 2>/dev/null)" ] || fail "the stopped run wrote a time"

fiberCase "$runDir/scene" "$runDir/flow" 2.5e-6 0.005 400
cd "$runDir/scene" || fail "no case scene"
runStep topoSet
runStep fiberSeed
runStep fiberFoam
"$PYTHON" "$testDir/check.py" "$runDir/scene" "$testDir/../fiberCases" \
    || fail "check.py (case: $runDir/scene)"
echo "pitzDailyScene: passed"
