#!/bin/bash
# Issue 10's gate tutorial (tutorials/gateContraction) at a small size: one
# pair (ramie in Moplen 3307), 8 fibers, 8 ms, the tutorial's own Allrun
# (flow, seeding, fibers, polylines, the C_I fit, plots, the ParaView
# picture). check.py checks that
# simpleFoam with BirdCarreau converged on the gate mesh, that fibers pass
# the gate (afterGate crossing rows), that no segment is lost or parked
# beyond a wall and the length is conserved with the outlet's, that the
# fibers stay in the plane (p_z = 0) and that every cut broke a hinge past
# theta_crit = 2 sigmaU l_h/(E d), recomputed from the case's own values.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh simpleFoam postProcess foamDictionary fiberSeed \
    fiberFoam fiberPostProcess pvpython xvfb-run
freshCase "$_projectDir/tutorials/gateContraction"
./Allclean >/dev/null 2>&1
./Allrun -pairs ramie-moplen3307 -count 8 -endTime 0.008 >log.Allrun 2>&1 \
    || { tail -30 log.Allrun 1>&2; fail "the tutorial's Allrun failed (log: $runDir/log.Allrun)"; }
"$PYTHON" "$testDir/check.py" "$runDir" fibers-ramie-moplen3307 \
    || fail "check.py (case: $runDir)"
# The C_I fit ran (fiberFitCI after fiberPostProcess): a summary row per
# control volume of the tutorial's fiberFitCIDict (fitted or skipped: 8
# fibers are too few near the pathlines to fit)
summary=fibers-ramie-moplen3307/postProcessing/fiberFitCI/summary.csv
grep -q "^upstream,closureFree,true," "$summary" && grep -q "^gate,closureFree,true," "$summary" \
    || fail "no fiberFitCI summary rows for upstream and gate in $runDir/$summary"
# The ParaView picture: written, and not blank (the fibers are black)
[ -s gateFibers.png ] || fail "no gateFibers.png (log: $runDir/log.renderGate)"
"$PYTHON" - gateFibers.png <<'PYEOF' || fail "gateFibers.png shows no fibers"
import sys
import matplotlib.image as mpimg
# (the title above row 60 and the colour bar right of column 1000 are black
# text too: only the flow's area counts)
img = mpimg.imread(sys.argv[1])[60:, :1000, :3]
dark = (img.max(axis=2) < 0.1).sum()
print(f"gateFibers.png: {dark} black pixels in the flow's area")
sys.exit(0 if dark > 500 else 1)
PYEOF
echo "gateContraction: passed"
