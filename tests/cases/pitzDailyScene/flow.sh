#!/bin/bash
# The flow of the pitzDaily scene: OpenFOAM's own simpleFoam pitzDaily
# tutorial, as a user would change it for a polymer melt (laminar,
# BirdCarreau), on its mesh at half the resolution in x and y (3,122
# cells, so the test stays short). Usage: flow.sh <case directory>
# (sourced by run.sh after caseFunctions.sh).
flowCase()
{
    local tut="$FOAM_TUTORIALS/incompressible/simpleFoam/pitzDaily"
    [ -d "$tut" ] || fail "no OpenFOAM tutorial $tut (run bin/fiberFoam-setup)"
    rm -rf "$1" && mkdir -p "$1" && cp -r "$tut"/. "$1"/
    cd "$1" || fail "cannot enter $1"
    # Half the cells in x and y (the block pairs keep matching counts)
    sed -i -e 's/(18 30 1)/(9 15 1)/' -e 's/(180 27 1)/(90 14 1)/' \
        -e 's/(180 30 1)/(90 15 1)/' -e 's/(25 27 1)/(13 14 1)/' \
        -e 's/(25 30 1)/(13 15 1)/' system/blockMeshDict
    foamDictionary -entry simulationType -set laminar \
        constant/turbulenceProperties >/dev/null \
        || fail "could not set laminar flow"
    cat > constant/transportProperties <<'EOD'
FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }
// A shear-thinning melt analogue: nu from 1e-3 down to 1e-5 m^2/s
transportModel  BirdCarreau;
BirdCarreauCoeffs { nu0 1e-3; nuInf 1e-5; k 0.01; n 0.5; }
EOD
    foamDictionary -entry functions -remove system/controlDict >/dev/null
    foamDictionary -entry writeInterval -set 2000 system/controlDict >/dev/null
    runStep blockMesh
    runStep simpleFoam
    grep -q "SIMPLE solution converged" log.simpleFoam \
        || fail "simpleFoam did not converge in 2000 iterations (log: $PWD/log.simpleFoam)"
    cd - >/dev/null || fail "cd back"
}
