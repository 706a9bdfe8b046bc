#!/bin/bash
# fiberFoam on a tiny blockMesh case with fibers read from CSV; foamToVTK
# then converts the cloud to .vtp files whose point count equals the number
# of segments. Run in ascii and in binary.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary fiberSeed fiberFoam foamToVTK
base="$runDir"
for fmt in ascii binary
do
    runDir="$base/$fmt"
    freshCase "$FIBERFOAM_DIR/tutorials/fibersInBox"
    foamDictionary -entry writeFormat -set "$fmt" system/controlDict >/dev/null \
        || fail "could not set writeFormat $fmt"
    runStep blockMesh
    runStep fiberSeed
    runStep fiberFoam
    runStep foamToVTK
    "$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py ($fmt)"
done
echo "fibersInBox: passed"
