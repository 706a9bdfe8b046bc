#!/bin/bash
# fiberSeed: straight non-overlapping fibers generated in a box, a cylinder
# and a cellZone of a small blockMesh case (count and volume-fraction
# targets, distributions, orientations, lattice, relax and grow packing), the
# same cloud for the same seed, and FatalIOError for bad dictionaries and for
# a region that misses the mesh.
# check.py checks the clouds (overlap with its own segment distance).
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed
freshCase "$testDir/case"
runStep blockMesh
mkdir -p results

seedCase()
{
    runStep -s "$2" fiberSeed -dict "system/fiberSeedDict.$1"
    rm -rf "results/$2"
    mv 0/lagrangian/fiberCloud "results/$2" || fail "fiberSeed $1 wrote no cloud"
}
for name in count countSeed2 aligned planar lengths cylinder cellZone relax grow25 growCylinder
do
    seedCase "$name" "$name"
done
seedCase count countAgain

# Bad input stops with an error that names the dictionary and the keyword
expectError()
{
    local name="$1"
    shift
    local log="log.fiberSeed.$name"
    rm -rf 0/lagrangian
    if fiberSeed -dict "system/fiberSeedDict.$name" >"$log" 2>&1
    then
        fail "fiberSeed accepted system/fiberSeedDict.$name (log: $runDir/$log)"
    fi
    local pattern
    for pattern in "$@" "fiberSeedDict.$name"
    do
        grep -q -- "$pattern" "$log" \
            || fail "$log does not say '$pattern'"
    done
    [ ! -e 0/lagrangian/fiberCloud/positions ] \
        || fail "fiberSeed wrote a cloud for fiberSeedDict.$name"
}
expectError badKeyword "FATAL IO ERROR" "Entry 'length' not found"
expectError badMethod "FATAL IO ERROR" "Unknown method 'boxx'" "csv box cylinder cellZone"
expectError badOrientation "FATAL IO ERROR" "Unknown type 'random3d'" "random3D randomPlanar"
expectError badTarget "FATAL IO ERROR" "exactly one of the keywords count and volumeFraction"
expectError saturated "FATAL ERROR" "volume fraction reached" "after maxAttempts 200"

# A region that misses the mesh is said to miss it, before any packing, and
# nothing at all is written to the start time's lagrangian/: a box beyond
# the mesh, and a cylinder whose bounding box overlaps the mesh's
meshBounds="the mesh's bounding box is (0 0 0) (0.001 0.0005 0.0005)"
expectError boxOutside "FATAL IO ERROR" "does not intersect the mesh" \
    "boxCoeffs min (0.002 5e-05 5e-05) max (0.003 0.00045 0.00045)" \
    "$meshBounds" "bounding boxes do not overlap" "Hint:"
[ ! -e 0/lagrangian ] || fail "fiberSeed wrote 0/lagrangian for fiberSeedDict.boxOutside"
expectError cylinderOutside "FATAL IO ERROR" "does not intersect the mesh" \
    "cylinderCoeffs p1 (0.0011 0.0006 0.0001) p2 (0.0011 0.0006 0.0004) radius 0.00013" \
    "$meshBounds" "bounding boxes overlap, but no sample point" "Hint:"
[ ! -e 0/lagrangian ] || fail "fiberSeed wrote 0/lagrangian for fiberSeedDict.cylinderOutside"

"$PYTHON" "$testDir/check.py" "$runDir" || fail "check.py"
echo "fiberSeed: passed"
