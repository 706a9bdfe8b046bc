#!/bin/bash
# fiberFoam -parallel (mpirun, 2 ranks) with contacts and wallPlanes on a wall
# patch cut by the decomposition stops at the start with an explicit message
# (each processor would place the planes from its own faces: docs/parallel.md,
# stage 3; contacts across processors run: tests/cases/parallelContact), exit
# status non-zero, before the time loop; so does one whose processors lie
# within a fiber length of a wall they hold no face of.
# (Fibers across processors: tests/cases/parallelStraddle runs them on a 3-D
# mesh; on a 2-D mesh they stop: tests/cases/parallelJefferyOrbit.)
# A rotational cyclic pair (a 90 degree sector) runs (the chains are unwrapped
# by rigid transforms, see tests/cases/rotationalCyclic), but not with the
# contact model (no neighbour search across it: a message); a cyclicAMI pair
# stops with a message naming the patch.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

requireTools blockMesh foamDictionary fiberSeed fiberFoam decomposePar mpirun
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$runDir" && mkdir -p "$runDir"
"$PYTHON" "$testDir/../outlet/setup.py" "$runDir" "$testDir/../fiberCases" || fail "setup.py"
cd "$runDir" || fail "no case"
runStep blockMesh
runStep fiberSeed
cat > system/decomposeParDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
DICT
runStep decomposePar
foamDictionary -entry contact -set \
    "{ model excludedVolume; excludedVolumeCoeffs { nu 1; shearRateRef 1; } }" \
    constant/fiberCloudProperties >/dev/null || fail "could not set the contact model"
foamDictionary -entry wall -set "{ model wallPlanes; }" \
    constant/fiberCloudProperties >/dev/null || fail "could not set the wall model"
if mpirun --oversubscribe -np 2 fiberFoam -parallel >log.fiberFoam 2>&1
then
    fail "fiberFoam -parallel ran with contacts and a wall patch cut by the decomposition"
fi
grep -q "wall patch walls has faces on more than one processor" log.fiberFoam \
    || { cat log.fiberFoam 1>&2; fail "no explicit message for a wall patch across processors"; }
grep -q "Starting time loop" log.fiberFoam && fail "fiberFoam -parallel started the time loop"

# wallPlanes: a processor without faces of a wall within a fiber length plus
# the contact cut-off of its cells has no plane of it: a message at the start
"$PYTHON" "$testDir/../parallelContact/setup.py" near "$testDir/../fiberCases" near \
    || fail "parallelContact/setup.py near"
(
    cd near || exit 1
    runStep blockMesh
    runStep fiberSeed
    runStep decomposePar
    if mpirun --oversubscribe -np 2 fiberFoam -parallel >log.fiberFoam 2>&1
    then
        fail "fiberFoam -parallel ran with a wall plane missing on a processor"
    fi
    grep -q "holds no face of wall patch" log.fiberFoam \
        || { cat log.fiberFoam 1>&2; fail "no explicit message for a wall plane missing on a processor"; }
) || exit 1

freshCase "$FIBERFOAM_DIR/tutorials/fibersInBox"
cp "$testDir/sector/blockMeshDict" system/
cp "$testDir/sector/fibers.csv" constant/
runStep -s sector blockMesh
runStep -s sector fiberSeed
runStep -s sector fiberFoam
grep -q "periodic transforms" log.fiberFoam.sector \
    || { cat log.fiberFoam.sector 1>&2; fail "no periodic transforms logged for the sector"; }
cp constant/fiberCloudProperties constant/fiberCloudProperties.orig
foamDictionary -entry contact -set \
    "{ model excludedVolume; excludedVolumeCoeffs { nu 1e-3; shearRateRef 1; } }" \
    constant/fiberCloudProperties >/dev/null || fail "could not set the contact model"
if fiberFoam >log.fiberFoam.sectorContact 2>&1
then
    fail "fiberFoam ran with contacts on a mesh with a rotational cyclic"
fi
grep -q "contacts on a mesh with a rotational cyclic patch pair are not supported" \
    log.fiberFoam.sectorContact \
    || { cat log.fiberFoam.sectorContact 1>&2; fail "no explicit message for contacts with a rotational cyclic"; }
cp constant/fiberCloudProperties.orig constant/fiberCloudProperties

# cyclicAMI: the same sector with the pair as cyclicAMI
sed 's/type            cyclic;/type            cyclicAMI;/' "$testDir/sector/blockMeshDict" \
    > system/blockMeshDict
rm -rf constant/polyMesh 0.* [1-9]*
runStep -s ami blockMesh
runStep -s ami fiberSeed
if fiberFoam >log.fiberFoam.ami 2>&1
then
    fail "fiberFoam ran on a mesh with a cyclicAMI pair"
fi
grep -q "patch side0 of type cyclicAMI is not supported" log.fiberFoam.ami \
    || { cat log.fiberFoam.ami 1>&2; fail "no explicit message for the cyclicAMI pair"; }
echo "parallelMessage: passed"
