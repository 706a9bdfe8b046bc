#!/bin/bash
# fiberPostProcess on clouds of known fibers in the fibersInBox mesh, one
# cloud per time (fiberSeed at start times 0, 1 and 2):
#   0: the tutorial's three fibers (general, one bent out of plane)
#   1: aligned.csv, all fibers along +-x: A = diag(1, 0, 0) exactly
#   2: mix.csv, a known mix: analytic A, A4, psi(phi), lengths
# then fiberPostProcess -plots over all times, fiberPostProcess -latestTime
# (the .vtp.series must keep all times) and a bad option that must stop.
# check.py compares the polylines, fields and CSVs with the CSV input and
# the analytic values, and checks the PNGs.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary postProcess fiberSeed fiberPostProcess fiberPlots

freshCase "$FIBERFOAM_DIR/tutorials/fibersInBox"
# 17 digits: the cloud (barycentric coordinates, directions, lengths) and
# the fields round-trip exactly through ASCII
foamDictionary -entry writePrecision -set 17 system/controlDict >/dev/null \
    || fail "could not set writePrecision"
cp "$testDir/aligned.csv" "$testDir/mix.csv" constant/ || fail "could not copy the CSVs"

runStep blockMesh
runStep -s 0 fiberSeed

seedAt()
{
    local time="$1" name="$2" diameter="$3"
    cp system/fiberSeedDict "system/fiberSeedDict.$name" || fail "cp fiberSeedDict"
    foamDictionary -entry csvCoeffs/file -set "\"<constant>/$name.csv\"" \
        "system/fiberSeedDict.$name" >/dev/null || fail "could not set csvCoeffs/file"
    foamDictionary -entry csvCoeffs/diameter -set "$diameter" \
        "system/fiberSeedDict.$name" >/dev/null || fail "could not set csvCoeffs/diameter"
    foamDictionary -entry startTime -set "$time" system/controlDict >/dev/null \
        || fail "could not set startTime $time"
    runStep -s "$name" fiberSeed -dict "system/fiberSeedDict.$name"
}
seedAt 1 aligned 2e-5
seedAt 2 mix 3e-5
foamDictionary -entry startTime -set 0 system/controlDict >/dev/null \
    || fail "could not reset startTime"

# The cell volumes V as OpenFOAM computes them, for the volume-fraction sum
runStep postProcess -func writeCellVolumes
runStep fiberPostProcess -plots
runStep -s latest fiberPostProcess -latestTime

# A flow direction normal to the psi plane has no in-plane angle: must stop
if fiberPostProcess -latestTime -flowDirection '(0 0 1)' >log.badOption 2>&1
then
    fail "fiberPostProcess accepted -flowDirection normal to -planeNormal"
fi
grep -q "Option -flowDirection" log.badOption \
    || fail "the error for a bad -flowDirection does not name the option (log.badOption)"

"$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py"
echo "fiberPostProcess: passed"
