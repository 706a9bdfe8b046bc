#!/bin/bash
# The trade study's buckling reference at small size (check.py): a fiber on
# the compression axis of planar extension grows at the rate of the
# discrete chain's linear analysis stepped with the run's scheme, and
# buckles at its onset (docs/tradeStudy.md, scene buckling).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir" && cd "$runDir" || fail "no run directory $runDir"
"$PYTHON" "$testDir/check.py" "$runDir" > log.check 2>&1
rc=$?
cat log.check
[ "$rc" -eq 0 ] || fail "the buckling rates are off the analysis (log: $runDir/log.check)"
echo "bucklingRate: passed"
