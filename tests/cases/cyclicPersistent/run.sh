#!/bin/bash
#------------------------------------------------------------------------------
# Fibers across translational cyclic pairs on the persistent data path
# (docs/openfoam-layer.md "The data path"): a periodic box (cyclic on all
# three pairs, the stepRate benchmark's flow at 12 x 12 x 10 cells) with 600
# fibers of 4 segments, 90 steps, writes every 30.
#   1. default: the fibers at the cyclic faces walk through them (0 fiber
#      steps on the particle path);
#   2. FIBERFOAM_CYCLIC_PARTICLEPATH=1: the old treatment (they take the
#      particle path every step: > 0 such steps);
#   3. every written cloud field of 1 and 2 byte-identical (binary) at
#      every write (the chain moves to its image at the same gather as the
#      particle path moves it, so the core state is the same to the bit);
#   4. a restart of 1 from its first write: its cloud fields equal 1's at
#      the later writes (uniform/time's value differs in the last digit:
#      OpenFOAM sums the time steps from another start).
# Run time: about 20 s.
#------------------------------------------------------------------------------
. "$(dirname "$0")/../caseFunctions.sh" "$1"
requireTools blockMesh fiberSeed fiberFoam
setup="$_projectDir/benchmarks/cases/stepRate/setup.py"

rm -rf "$runDir"
mkdir -p "$runDir/flow/system" "$runDir/flow/constant" "$runDir/flow/0"
cd "$runDir" || fail "cannot enter $runDir"
"$PYTHON" "$setup" flow flow 12 12 10 || fail "setup.py flow"
(cd flow && runStep blockMesh)
mkdir -p seeded/system seeded/constant
cp -r flow/constant/polyMesh seeded/constant/
"$PYTHON" "$setup" fibers seeded cellCentreGradient slenderBody 600 90 \
    || fail "setup.py fibers"
foamDictionary -entry writeInterval -set 30 seeded/system/controlDict >/dev/null \
    || fail "foamDictionary writeInterval"
(cd seeded && runStep fiberSeed)

times="1.2 2.4 3.6"
cp -r seeded walk
cp -r seeded particlePath
(cd walk && runStep fiberFoam)
(cd particlePath && FIBERFOAM_CYCLIC_PARTICLEPATH=1 runStep fiberFoam)

steps()
{
    grep "fiber steps on the particle path" "$1/log.fiberFoam" | tail -1 \
        | sed 's/.*fiber steps on the particle path \([0-9]*\).*/\1/'
}
nWalk=$(steps walk)
nOld=$(steps particlePath)
echo "fiber steps on the particle path: walk $nWalk, particle path $nOld"
[ -n "$nWalk" ] && [ -n "$nOld" ] || fail "no data path line in the logs"
[ "$nWalk" -eq 0 ] || fail "$nWalk fiber steps on the particle path with the cyclic walk (expected 0)"
[ "$nOld" -gt 0 ] || fail "no fiber crossed a cyclic face: the test does not test the walk"

for t in $times
do
    [ -d "walk/$t/lagrangian/fiberCloud" ] || fail "walk/$t not written"
    diff -r "walk/$t/lagrangian" "particlePath/$t/lagrangian" >/dev/null \
        || fail "time $t: the fields differ between the cyclic walk and the particle path"
done
echo "every field identical at $times"

cp -r seeded restart
cp -r walk/1.2 restart/
foamDictionary -entry startFrom -set latestTime restart/system/controlDict >/dev/null \
    || fail "foamDictionary startFrom"
(cd restart && runStep fiberFoam)
for t in 2.4 3.6
do
    diff -r "walk/$t/lagrangian" "restart/$t/lagrangian" >/dev/null \
        || fail "time $t: the restart from 1.2 differs from the uninterrupted run"
done
echo "restart from 1.2 identical at 2.4 and 3.6"
echo "TEST PASSED"
