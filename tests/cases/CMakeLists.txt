# Case tests and OpenFOAM-layer tests: shell scripts that source etc/bashrc
# themselves and run real OpenFOAM programs. Each gets its own run directory.
set(CASE_RUN_DIR ${CMAKE_BINARY_DIR}/cases)

function(fiberfoam_case_test name script label)
    add_test(NAME ${label}/${name}
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${CASE_RUN_DIR}/${name})
    set_tests_properties(${label}/${name} PROPERTIES LABELS ${label} TIMEOUT 600)
endfunction()

fiberfoam_case_test(fiberSegmentIO fiberSegmentIO/run.sh foam)
fiberfoam_case_test(setupModes setupModes/run.sh foam)
fiberfoam_case_test(frozenViscosity frozenViscosity/run.sh case)
fiberfoam_case_test(fibersInBox fibersInBox/run.sh case)
fiberfoam_case_test(fiberSeed fiberSeed/run.sh case)
fiberfoam_case_test(fiberPostProcess fiberPostProcess/run.sh case)
fiberfoam_case_test(jefferyOrbit jefferyOrbit/run.sh case)
fiberfoam_case_test(fiberCloudPropertiesErrors fiberCloudPropertiesErrors/run.sh case)
fiberfoam_case_test(restart restart/run.sh case)
fiberfoam_case_test(breakage breakage/run.sh case)
fiberfoam_case_test(contactOverlap contactOverlap/run.sh case)
fiberfoam_case_test(twoD twoD/run.sh case)
fiberfoam_case_test(wallStop wallStop/run.sh case)
fiberfoam_case_test(wallPatches wallPatches/run.sh case)
fiberfoam_case_test(outlet outlet/run.sh case)
fiberfoam_case_test(parallelMessage parallelMessage/run.sh case)
fiberfoam_case_test(rotationalCyclic rotationalCyclic/run.sh case)
fiberfoam_case_test(outletPatches outletPatches/run.sh case)
fiberfoam_case_test(killRestart killRestart/run.sh case)

# The project's shell scripts: shellcheck warnings fail (variables that come
# from sourced OpenFOAM/fiberFoam files are exempt: SC2154, SC1090, SC1091)
find_program(SHELLCHECK shellcheck)
if(NOT SHELLCHECK)
    set(SHELLCHECK shellcheck)  # the test then fails with "not found"
endif()
file(GLOB_RECURSE PROJECT_SCRIPTS CONFIGURE_DEPENDS
    ${CMAKE_SOURCE_DIR}/tests/cases/*.sh ${CMAKE_SOURCE_DIR}/benchmarks/*.sh
    ${CMAKE_SOURCE_DIR}/tutorials/*/Allrun
    ${CMAKE_SOURCE_DIR}/tutorials/*/Allclean)
add_test(NAME lint/shellcheck
    COMMAND ${SHELLCHECK} -S warning -e SC2154,SC1090,SC1091
        ${CMAKE_SOURCE_DIR}/Allwmake ${CMAKE_SOURCE_DIR}/Alltest ${CMAKE_SOURCE_DIR}/Allrun
        ${CMAKE_SOURCE_DIR}/Allwclean ${CMAKE_SOURCE_DIR}/Allbench ${CMAKE_SOURCE_DIR}/.ci/run
        ${CMAKE_SOURCE_DIR}/bin/fiberFoam-setup ${PROJECT_SCRIPTS})
set_tests_properties(lint/shellcheck PROPERTIES LABELS lint)

# The OpenFOAM layer: no function longer than 80 lines
add_test(NAME lint/functionLength
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/lint/functionLength.py
        ${CMAKE_SOURCE_DIR}/src/fiberCloud)
set_tests_properties(lint/functionLength PROPERTIES LABELS lint)
fiberfoam_case_test(paraviewRender paraviewRender/run.sh case)
fiberfoam_case_test(poiseuilleInterpolation poiseuilleInterpolation/run.sh case)
fiberfoam_case_test(timeSeries timeSeries/run.sh case)
fiberfoam_case_test(interFoamMixture interFoamMixture/run.sh case)
fiberfoam_case_test(functionObject functionObject/run.sh case)
fiberfoam_case_test(eulerianFields eulerianFields/run.sh case)
fiberfoam_case_test(profileSwitch profileSwitch/run.sh case)
fiberfoam_case_test(userLaw userLaw/run.sh case)
fiberfoam_case_test(keywordForms keywordForms/run.sh case)
fiberfoam_case_test(badInput badInput/run.sh case)
fiberfoam_case_test(twoDContact twoDContact/run.sh case)
fiberfoam_case_test(contactBreakage contactBreakage/run.sh case)
fiberfoam_case_test(pitzDailyScene pitzDailyScene/run.sh case)
fiberfoam_case_test(gateContraction gateContraction/run.sh case)
fiberfoam_case_test(snakeOrbit snakeOrbit/run.sh case)
fiberfoam_case_test(stabilityCorners stabilityCorners/run.sh case)
fiberfoam_case_test(adaptiveTimeStep adaptiveTimeStep/run.sh case)
fiberfoam_case_test(fiberFitCI fiberFitCI/run.sh case)
fiberfoam_case_test(freeSurface fountainFlow/freeSurface.sh case)
fiberfoam_case_test(fountainFlow fountainFlow/run.sh case)
fiberfoam_case_test(shearCell shearCell/run.sh case)
fiberfoam_case_test(compressionMolding compressionMolding/run.sh case)
fiberfoam_case_test(parallelJefferyOrbit parallelJefferyOrbit/run.sh case)
fiberfoam_case_test(parallelFunctionObject parallelFunctionObject/run.sh case)
fiberfoam_case_test(parallelBreakage parallelBreakage/run.sh case)
fiberfoam_case_test(denseContact16 denseContact/run.sh case)
fiberfoam_case_test(denseContact35 denseContact/run.sh case)
fiberfoam_case_test(stabilityDenseCorners stabilityDenseCorners/run.sh case)
fiberfoam_case_test(parallelStraddle parallelStraddle/run.sh case)
fiberfoam_case_test(neighbourCheck neighbourCheck/run.sh case)
fiberfoam_case_test(contactViscosity contactViscosity/run.sh case)
fiberfoam_case_test(cyclicPersistent cyclicPersistent/run.sh case)
fiberfoam_case_test(bucklingRate bucklingRate/run.sh case)
fiberfoam_case_test(parallelFlowCase parallelFlowCase/run.sh case)
fiberfoam_case_test(parallelContact parallelContact/run.sh case)
