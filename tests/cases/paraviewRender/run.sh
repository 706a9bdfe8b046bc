#!/bin/bash
# ParaView opens the fiber case with its own OpenFOAM reader (pvpython, a
# real client, under xvfb-run): the cloud's point count equals the number of
# segments, and the render differs from the same view of the same case with
# an empty cloud in pixels of the fibers' own colour (pure red). A mesh
# outline alone (black) cannot pass. ParaView's reader lists clouds only
# in written times after 0, so fiberFoam runs first.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam pvpython xvfb-run
base="$runDir"

# The fibers case, and the same case with an empty cloud
for variant in fibers empty
do
    runDir="$base/$variant"
    freshCase "$FIBERFOAM_DIR/tutorials/fibersInBox"
    if [ "$variant" = empty ]
    then
        # keep the header, drop every hinge row: fiberSeed writes 0 segments
        grep -v '^[0-9]' constant/fibers.csv > constant/fibers.csv.new
        mv constant/fibers.csv.new constant/fibers.csv
    fi
    runStep blockMesh
    runStep fiberSeed
    if [ "$variant" = empty ]
    then
        # fiberFoam stops on a case without fibers (issue 9): the empty
        # case is rendered at its start time
        fiberFoam > log.fiberFoam 2>&1 && fail "fiberFoam ran without fibers"
        grep -q "No fibers at the start time" log.fiberFoam \
            || fail "fiberFoam: no message for the case without fibers"
    else
        runStep fiberFoam
    fi
done

nSeg="$(grep -o 'Seeded [0-9]* fibers, [0-9]* segments' "$base/fibers/log.fiberSeed" | awk '{print $4}')"
[ -n "$nSeg" ] && [ "$nSeg" -gt 0 ] || fail "could not read the segment count from log.fiberSeed"

cd "$base" || fail "cannot enter $base"
# render <case> <png> <expected points>: pvpython under xvfb-run (-a: a free
# display number; ParaView needs an X server for its render window). A
# render window that cannot reach the X server (Xvfb lost under load, or a
# display number raced by another xvfb-run on the machine) is retried, up
# to four tries; any other failure fails at once
render()
{
    local name="${1##*/}" try server="-a"
    for try in 1 2 3 4
    do
        # shellcheck disable=SC2086
        if xvfb-run $server -s "-screen 0 1024x768x24" pvpython "$testDir/render.py" "$1" "$2" "$3" \
            >"log.pvpython.$name" 2>&1
        then
            return 0
        fi
        grep -q "bad X server connection\|cannot open display\|Xvfb failed to start" "log.pvpython.$name" || break
        # (-a takes the lowest free number, which a concurrent xvfb-run
        # races for too: the next tries take a random one)
        server="-n $((200 + RANDOM % 700))"
        echo "paraviewRender: no X server connection for $name (try $try), retrying"
        sleep 2
    done
    cat "log.pvpython.$name"
    fail "pvpython on the $name case"
}
render "$base/fibers" fibers.png "$nSeg"
render "$base/empty" empty.png -1
grep "^POINTS" log.pvpython.fibers log.pvpython.empty

"$PYTHON" "$testDir/comparePixels.py" fibers.png empty.png "$nSeg" || fail "render comparison"
echo "paraviewRender: passed"
