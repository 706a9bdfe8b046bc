#!/bin/bash
# fiberFoam with adjustTimeStep (docs/model.md "Adaptive time stepping"):
# two rigid rods in a Poiseuille channel, the step from the fastest local
# flow rate on the fibers; adaptive.py derives and checks the settled step,
# the growth damping and the Jeffery period against the closed form and a
# fixed-step run.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir" && cd "$runDir" || fail "no run directory $runDir"
"$PYTHON" "$testDir/adaptive.py" "$runDir" || fail "adaptive.py (case: $runDir)"
