#!/bin/bash
# The fibers of the pitzDaily scene (sourced by run.sh): a fiberFoam case on
# the flow case's mesh, 300 flexible fibers seeded coplanar upstream of the
# step (L 2-5 mm, d 0.1 mm, 5 segments), with every sub-model a gate scene
# uses together: excludedVolume contacts with Coulomb friction, the walls
# of the mesh (wallPatches), implicit bending, AB2 and criticalAngle
# breakage (issue 9's case). Usage: fiberCase <fiber case> <flow case> <dt>
# <endTime> <writeInterval (steps)>
fiberCase()
{
    local d="$1" flow="$2"
    rm -rf "$d" && mkdir -p "$d/constant" "$d/system"
    cp -r "$flow/constant/polyMesh" "$d/constant/"
    cp "$flow"/system/{fvSchemes,fvSolution} "$d/system/"
    cat > "$d/system/controlDict" <<EOD
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application fiberFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime $4; deltaT $3; writeControl timeStep; writeInterval $5;
purgeWrite 0; writeFormat ascii; writePrecision 17; writeCompression off;
timeFormat general; timePrecision 10; runTimeModifiable false;
EOD
    cat > "$d/system/fiberSeedDict" <<'EOD'
FoamFile { version 2.0; format ascii; class dictionary; object fiberSeedDict; }
cloud fiberCloud;
method cellZone;
cellZoneCoeffs { name fiberZone; }
count 300;
length { distribution uniform; min 2e-3; max 5e-3; }
diameter { distribution fixed; value 1e-4; }
nSegments 5;
orientation { type randomPlanar; normal (0 0 1); }
seed 1;
EOD
    # The seeding zone: the inlet channel, and behind the step, where the
    # recirculation brings fibers onto the lower wall and the step's face
    cat > "$d/system/topoSetDict" <<'EOD'
FoamFile { version 2.0; format ascii; class dictionary; object topoSetDict; }
actions
(
    { name fiberZone; type cellSet; action new; source boxToCell;
      boxes ((-0.0200 0.0005 -1) (-0.0005 0.0249 1)
             ( 0.0005 -0.0249 -1) (0.0200 -0.0005 1)); }
    { name fiberZone; type cellZoneSet; action new; source setToCellZone;
      set fiberZone; }
);
EOD
    cat > "$d/constant/fiberCloudProperties" <<EOD
FoamFile { version 2.0; format ascii; class dictionary; object fiberCloudProperties; }
material { rho 1000; E 1e7; sigmaU 2e5; }
hydrodynamics { model beadChain; }
flowProvider { model frozen; frozenCoeffs { case "$flow"; time latestTime; } }
integrator { model adamsBashforth2; }
bending { model linearHinge; linearHingeCoeffs { implicit true; } }
contact
{
    model excludedVolume;
    // eta: the flow's; Aev: eta gdot l^2 of the longest segment (1 mm, eta
    // 0.908 Pa s), the scale this scene's bounds were set with (the
    // default is now eta gdot L^2, docs/core-contact.md)
    excludedVolumeCoeffs { shearRateRef 1000; Aev 9.07e-4; }
}
friction { model coulomb; coulombCoeffs { mu 0.3; } }
wall { model wallPatches; }
breakage { model criticalAngle; criticalAngleCoeffs { breakagePeriod 1; } }
logInterval 100;
EOD
}
