#!/bin/bash
# Data safety: the restart case (contacts, friction, walls, breakage, AB2;
# deltaT 1e-5, binary output every 10000 steps) run 0 -> 1 uninterrupted; then
#   sigkill: killed with SIGKILL at a random-ish moment after a few writes,
#            restarted from the latest time with the completion marker
#            (fiberCloudComplete), the later times deleted;
#   sigterm: SIGTERM after a few writes: fiberFoam writes the current time
#            and ends with exit 0; restarted from latestTime;
#   writeNow: runTimeModifiable true, controlDict changed to stopAt writeNow
#            after a few writes: fiberFoam writes the current time (cloud,
#            fiberCloudState, marker) and ends with exit 0; restarted from
#            latestTime with stopAt endTime.
# Every Lagrangian file and the fiberCloudState at time 1 must be byte-
# identical to the uninterrupted run's. Then the restart check: a time
# whose marker is missing (a write killed midway), or a continuation time
# without fiberCloudState, stops with a message naming the time and file.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh fiberSeed fiberFoam foamDictionary
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/../restart/setup.py" "$runDir/full" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir/full" || fail "no case"
foamDictionary -entry writeInterval -set 10000 system/controlDict >/dev/null && foamDictionary -entry deltaT -set 1e-5 system/controlDict >/dev/null && foamDictionary -entry logInterval -set 1000 constant/fiberCloudProperties >/dev/null || fail "foamDictionary"
runStep blockMesh
runStep fiberSeed
rm -rf "$runDir/fresh" && cp -r "$runDir/full" "$runDir/fresh"
runStep fiberFoam
[ -f 1/uniform/lagrangian/fiberCloud/fiberCloudComplete ] || fail "no completion marker at time 1"

# The latest time of case $1 with the completion marker
latestComplete()
{
    local t best=""
    for t in $(foamListTimes -case "$1" 2>/dev/null)
    do
        [ -f "$1/$t/uniform/lagrangian/fiberCloud/fiberCloudComplete" ] && best=$t
    done
    echo "$best"
}

# Files at time 1 of case $1 that differ from the uninterrupted run
compareAt1()
{
    local f g n=0 d=0
    for f in "$runDir/full"/1/lagrangian/fiberCloud/* "$runDir/full"/1/uniform/lagrangian/fiberCloud/*
    do
        g="$runDir/$1/${f#"$runDir/full"/}"
        n=$((n + 1))
        if ! cmp -s "$f" "$g"
        then
            d=$((d + 1))
            echo "    differs: ${f#"$runDir/full"/}" 1>&2
        fi
    done
    echo "$n $d"
}

for sig in KILL TERM writeNow
do
    c=sig$sig
    [ "$sig" = writeNow ] && c=writeNow
    cp -r "$runDir/fresh" "$runDir/$c"
    cd "$runDir/$c" || fail "no $c"
    if [ "$sig" = writeNow ]
    then
        # The edit is made now and moved in mid-run (a rename: fiberFoam
        # never reads half a file). Time takes a controlDict as changed
        # when its time stamp is more than fileModificationSkew (10 s)
        # past the one it started with: the controlDict was written a
        # minute before the run
        foamDictionary -entry runTimeModifiable -set true system/controlDict >/dev/null || fail "foamDictionary"
        cp system/controlDict controlDict.writeNow
        foamDictionary -entry stopAt -set writeNow controlDict.writeNow >/dev/null || fail "foamDictionary"
        touch -d "1 minute ago" system/controlDict || fail "touch"
    fi
    fiberFoam > log.fiberFoam.1 2>&1 &
    pid=$!
    # after a few writes (time 0.3 complete), a random-ish delay
    for _ in $(seq 1 600)
    do
        [ -f 0.3/uniform/lagrangian/fiberCloud/fiberCloudComplete ] && break
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.05
    done
    # (short against the rest of the run, 0.7 of it, about 1 s: the kill
    # must come before the end on a quiet machine too)
    sleep "0.0$((RANDOM % 10))"
    if [ "$sig" = writeNow ]
    then
        kill -0 "$pid" 2>/dev/null || fail "$c: fiberFoam ended before the edit (too fast a case)"
        mv controlDict.writeNow system/controlDict || fail "$c: mv"
    else
        kill -"$sig" "$pid" 2>/dev/null || fail "$c: fiberFoam ended before the kill (too fast a case)"
    fi
    wait "$pid"
    rc=$?
    if [ "$sig" != KILL ]
    then
        [ "$rc" -eq 0 ] || fail "$c: fiberFoam exited $rc on $sig (log.fiberFoam.1)"
        if [ "$sig" = TERM ]
        then
            grep -q "signal 15 (SIGTERM): writing time" log.fiberFoam.1 || fail "$c: no stop message"
        else
            grep -q "fiberFoam: stopAt writeNow (.*controlDict.*): writing time" log.fiberFoam.1 || fail "$c: no stop message"
            [ -d 1 ] && fail "$c: the run reached time 1: the edit came after the end or was not seen"
            foamDictionary -entry stopAt -set endTime system/controlDict >/dev/null || fail "foamDictionary"
        fi
        t=$(latestComplete .)
        [ "$t" = "$(foamListTimes -latestTime 2>/dev/null | tail -1)" ] \
            || fail "$c: the latest time $(foamListTimes -latestTime | tail -1) is not complete"
        [ -f "$t/uniform/lagrangian/fiberCloud/fiberCloudState" ] || fail "$c: no fiberCloudState at $t"
        foamDictionary -entry startFrom -set latestTime system/controlDict >/dev/null || fail "foamDictionary"
    else
        t=$(latestComplete .)
        [ -n "$t" ] || fail "$c: no complete time after the kill"
        for d in $(foamListTimes -time "$t:" 2>/dev/null)
        do
            [ "$d" = "$t" ] || rm -rf "$d"
        done
        foamDictionary -entry startFrom -set startTime system/controlDict >/dev/null || fail "foamDictionary"
        foamDictionary -entry startTime -set "$t" system/controlDict >/dev/null || fail "foamDictionary"
    fi
    echo "$c: stopped at $(grep -o 'time [0-9.e-]*, fibers' log.fiberFoam.1 | tail -1), restart from $t"
    runStep fiberFoam
    grep -q "restart state from" log.fiberFoam || fail "$c: the restart did not read fiberCloudState"
    read -r n d < <(compareAt1 "$c")
    [ "$d" -eq 0 ] || fail "$c: $d of $n files at time 1 differ from the uninterrupted run"
    [ "$n" -ge 15 ] || fail "$c: only $n files compared"
    echo "$c: $n files at time 1 identical byte for byte"
done

# A restart from a write the uninterrupted run did not make (deterministic,
# where the signals' stop times are random): 0 -> 0.44 written only at 0.44,
# then 0.44 -> 1 as the full run. A write and a restart must both leave the
# state as the step left it (no renormalised direction, no other
# neighbour-list order): found failing at 0.438-0.5 with 9 files differing
cp -r "$runDir/fresh" "$runDir/offWrite"
cd "$runDir/offWrite" || fail "no offWrite"
foamDictionary -entry writeInterval -set 44000 system/controlDict >/dev/null && foamDictionary -entry endTime -set 0.44 system/controlDict >/dev/null || fail "foamDictionary"
runStep -s 1 fiberFoam
[ -f 0.44/uniform/lagrangian/fiberCloud/fiberCloudComplete ] || fail "offWrite: no complete time 0.44"
foamDictionary -entry writeInterval -set 10000 system/controlDict >/dev/null && foamDictionary -entry endTime -set 1 system/controlDict >/dev/null && foamDictionary -entry startFrom -set latestTime system/controlDict >/dev/null || fail "foamDictionary"
runStep fiberFoam
read -r n d < <(compareAt1 offWrite)
[ "$d" -eq 0 ] || fail "offWrite: $d of $n files at time 1 differ from the uninterrupted run (restart from 0.44)"
[ "$n" -ge 15 ] || fail "offWrite: only $n files compared"
echo "offWrite: restart from 0.44: $n files at time 1 identical byte for byte"

# A write killed midway: the marker is missing (the positions truncated)
expectStop()
{
    local c=$1 pattern=$2
    cd "$runDir/$c" || fail "no $c"
    rm -rf 0.6*  0.7* 0.8* 0.9* 1 log.fiberFoam
    foamDictionary -entry startFrom -set latestTime system/controlDict >/dev/null || fail "foamDictionary"
    if fiberFoam > log.fiberFoam 2>&1
    then
        fail "$c: fiberFoam ran from an incomplete time"
    fi
    grep -q "$pattern" log.fiberFoam || { tail -20 log.fiberFoam; fail "$c: no message '$pattern'"; }
    grep -q "Restart from the previous complete time" log.fiberFoam || fail "$c: no hint"
    echo "$c: stopped: $(grep -m1 "$pattern" log.fiberFoam)"
}
cp -r "$runDir/full" "$runDir/noMarker"
rm "$runDir/noMarker/0.5/uniform/lagrangian/fiberCloud/fiberCloudComplete"
truncate -s 100 "$runDir/noMarker/0.5/lagrangian/fiberCloud/positions"
expectStop noMarker '0.5/uniform/lagrangian/fiberCloud/fiberCloudState" is there, .*0.5/uniform/lagrangian/fiberCloud/fiberCloudComplete" .* is missing'
cp -r "$runDir/full" "$runDir/noState"
rm "$runDir/noState/0.5/uniform/lagrangian/fiberCloud/fiberCloudState"
expectStop noState '0.5/uniform/lagrangian/fiberCloud/fiberCloudState" is missing'
echo "killRestart: passed"
