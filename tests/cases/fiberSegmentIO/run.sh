#!/bin/bash
# fiberSegment fields: stream round trips (ASCII, native binary, non-native
# binary), then a cloud written and read back in ascii and in binary.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary Test-fiberSegmentIO
freshCase "$FIBERFOAM_DIR/tutorials/fibersInBox"

runStep blockMesh
runStep -s stream Test-fiberSegmentIO -stream
for fmt in ascii binary
do
    foamDictionary -entry writeFormat -set "$fmt" system/controlDict >/dev/null \
        || fail "could not set writeFormat $fmt"
    runStep -s "write.$fmt" Test-fiberSegmentIO -write
    head -c 2000 0/lagrangian/ioTest/fiberId | grep -q "format *$fmt;" \
        || fail "0/lagrangian/ioTest/fiberId was not written in $fmt"
    runStep -s "read.$fmt" Test-fiberSegmentIO -read
    grep -q "^PASSED" "log.Test-fiberSegmentIO.read.$fmt" || fail "read-back in $fmt"
    rm -rf 0
done
echo "fiberSegmentIO: all round trips passed"
