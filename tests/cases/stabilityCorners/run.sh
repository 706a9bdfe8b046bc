#!/bin/bash
# The 16 extreme corners of the stability map (issue 12, section 4;
# docs/tradeStudy.md "Stability map"): one fiber in analytic shear at
# E/(eta gdot) 1e-3 and 1e16, rp 5 and 300, one segment and the most with
# l/d >= 1 (5 and 64), gdot dt 0.01 (recommended) and 0.1, guard on, to
# strain 5. Each corner must be accurate (rigid fibers: the Jeffery angle
# within twice AB2's leading error term), or run with finite fields
# (flexible fibers: the guard's invariants held at every write), or stop
# with a FatalError and a non-zero exit with every written field finite.
# A corner that exits 0 with a nan or inf written, or beyond the bound, or
# crashes without a message fails. Then the scaling check: the same
# E/(eta gdot) at eta 1e-3, gdot 1e4 and eta 1e5, gdot 1e-2 gives the same
# record in gdot t.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir" && cd "$runDir" || fail "no run directory $runDir"
"$PYTHON" "$FIBERFOAM_DIR/benchmarks/tradeStudy/stabilityMap.py" --corners --work "$runDir" \
    > log.corners 2>&1
rc=$?
cat log.corners
[ "$rc" -eq 0 ] || fail "a corner is wrong or the scaling check failed (log: $runDir/log.corners)"
n=$(grep -cE ": +(accurate|ran|stopped)" log.corners)
[ "$n" -eq 16 ] || fail "$n corners reported, not 16"
# The stiff multi-segment corners must stop at the start, naming the rule
grep -E "S +1e\+16 .* segments (5|64) .*stopped" log.corners | grep -vq "too stiff" \
    && fail "a stiff corner stopped for another reason than the hinge stiffness"
echo "stabilityCorners: passed"
