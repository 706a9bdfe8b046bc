#!/bin/bash
# Four dense corners of the stability map (docs/tradeStudy.md "Dense
# packings"): the 16 % random cell and the 35 % planar bundles of
# tests/cases/denseContact at small size, guard on, to strain 1. Each must
# run with its invariants held (denseContact's check.py: no overlap beyond
# the derived bound, segments and length conserved, no guard violation) or
# stop with the guard's message and every written field finite; a run that
# exits 0 beyond the bound, writes a nan or inf, or crashes without a
# message fails. The map's outcomes are checked too: rp 5 fibers run at
# gdot dt 0.1; stiff 4-segment fibers (E/(eta gdot) 1e16) stop at the start
# on the hinge rule; one-segment rp 20 fibers at gdot dt 0.02 stop during
# the run on the overlap bound; the planar bundles run at 0.02.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam
rm -rf "$runDir" && mkdir -p "$runDir" && cd "$runDir" || fail "no run directory $runDir"
"$PYTHON" "$FIBERFOAM_DIR/benchmarks/tradeStudy/stabilityMap.py" --denseCorners --work "$runDir" \
    > log.denseCorners 2>&1
rc=$?
cat log.denseCorners
[ "$rc" -eq 0 ] || fail "a dense corner is wrong (log: $runDir/log.denseCorners)"
grep -Eq "^random16 S +1e-03 rp +5 segments +4 dt x10 *: +ran" log.denseCorners \
    || fail "rp 5 at gdot dt 0.1 did not run"
grep -E "^random16 S +1e\+16 .*stopped" log.denseCorners | grep -q "too stiff" \
    || fail "the stiff corner did not stop on the hinge rule"
grep -E "^random16 S +1e\+06 rp +20 segments +1 .*stopped" log.denseCorners \
    | grep -q "step from time .* beyond the bound" \
    || fail "the one-segment corner at gdot dt 0.02 did not stop on the overlap bound"
grep -Eq "^planar35 .*: +ran" log.denseCorners || fail "the planar bundles did not run"
echo "stabilityDenseCorners: passed"
