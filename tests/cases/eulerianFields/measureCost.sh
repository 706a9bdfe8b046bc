#!/bin/bash
# Timing only (not a CTest test): the CPU time of writing the Eulerian
# fields at a write time against the CPU time of one fiber step.
#   tests/cases/eulerianFields/measureCost.sh <run directory> [cells in x]
# The fibersInBox box with nx x nx/2 x nx/2 cells (default nx 40: 16000
# cells), 200 random fibers of 8 segments (1600 segments) in simple shear
# with linearHinge bending. Prints one JSON line per mesh:
#   stepCpu_s     (ExecutionTime of 110 steps - of 10 steps)/100, one
#                 write at the end of each run, no fields;
#   fieldsCpu_s   mean CPU of fiberEulerianFields::write (its log line,
#                 std::clock) over 10 write times (fiberA and
#                 fiberVolumeFraction, ASCII, writePrecision 10).
. "$(dirname "$0")/../caseFunctions.sh" "$1"
nx="${2:-40}"

requireTools blockMesh foamDictionary fiberSeed fiberFoam

freshCase "$FIBERFOAM_DIR/tutorials/fibersInBox"
sed -i "s/(20 10 10)/($nx $((nx/2)) $((nx/2)))/" system/blockMeshDict
cat > system/fiberSeedDict <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object fiberSeedDict; }
method      box;
boxCoeffs   { min (1e-4 1e-4 1e-4); max (1.9e-3 9e-4 9e-4); }
count       200;
length      { distribution fixed; value 4e-4; }
diameter    { distribution fixed; value 1e-5; }
nSegments   8;
orientation { type random3D; }
seed        1;
EOF
foamDictionary -entry flowProvider/analyticCoeffs \
    -set "{ flow simpleShear; shearRate 10; nu 1e-3; }" constant/fiberCloudProperties >/dev/null \
    || fail "flowProvider"
foamDictionary -entry bending -set "{ model linearHinge; }" constant/fiberCloudProperties >/dev/null \
    || fail "bending"
runStep blockMesh
runStep fiberSeed

cpuOf()
{
    sed -n 's/^ExecutionTime = \([0-9.e+-]*\) s.*/\1/p' "$1" | tail -1
}

run()
{
    local name="$1" steps="$2" interval="$3" fields="$4"
    rm -rf "$name"
    mkdir "$name"
    cp -r constant system 0 "$name"/
    foamDictionary -entry endTime -set "$(awk "BEGIN { print $steps*0.001 }")" \
        "$name/system/controlDict" >/dev/null || fail "endTime"
    foamDictionary -entry writeInterval -set "$interval" "$name/system/controlDict" >/dev/null \
        || fail "writeInterval"
    [ -n "$fields" ] && echo "eulerianFields ($fields);" >> "$name/constant/fiberCloudProperties"
    ( cd "$name" && runStep fiberFoam ) || fail "fiberFoam $name"
}

run short 10 10 ""
run long 110 110 ""
run fields 100 10 "fiberA fiberVolumeFraction"

stepCpu=$(awk "BEGIN { print ($(cpuOf long/log.fiberFoam) - $(cpuOf short/log.fiberFoam))/100 }")
fieldsCpu=$(sed -n 's/.*: wrote fiberA fiberVolumeFraction .*CPU \([0-9.e+-]*\) s)$/\1/p' \
    fields/log.fiberFoam | awk '{ s += $1; n++ } END { if (n) print s/n, n }')
cells=$((nx*nx*nx/4))
echo "{\"benchmark\": \"eulerianFields/write\", \"cells\": $cells, \"segments\": 1600," \
    "\"stepCpu_s\": $stepCpu, \"fieldsCpu_s\": ${fieldsCpu% *}, \"writes\": ${fieldsCpu#* }}"
