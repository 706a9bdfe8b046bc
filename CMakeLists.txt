# fiberFoam: the OpenFOAM-free numerical core (libfiberCore), its unit tests,
# benchmarks, and the CTest registration of the case tests.
# Allwmake configures this with FIBERFOAM_LIBBIN=platforms/$WM_OPTIONS/lib.
cmake_minimum_required(VERSION 3.16)
project(fiberFoam LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

set(FIBERFOAM_LIBBIN "${CMAKE_BINARY_DIR}/lib" CACHE PATH
    "Where libfiberCore.so goes (Allwmake: platforms/$WM_OPTIONS/lib)")
set(FIBERFOAM_TESTS_CASES ON CACHE BOOL "Register the OpenFOAM case tests")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(LAPACK REQUIRED)
find_library(LAPACKE_LIB lapacke REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

# ---- libfiberCore: one folder per concern, every .C in them -----------------
file(GLOB_RECURSE FIBERCORE_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_SOURCE_DIR}/src/fiberCore/*.C)
add_library(fiberCore SHARED ${FIBERCORE_SOURCES})
target_include_directories(fiberCore PUBLIC ${CMAKE_SOURCE_DIR}/src/fiberCore)
target_link_libraries(fiberCore PUBLIC Eigen3::Eigen PRIVATE ${LAPACKE_LIB} ${LAPACK_LIBRARIES})
target_compile_options(fiberCore PRIVATE -Wall -Wextra)
target_link_options(fiberCore PRIVATE -Wl,--no-undefined)
set_target_properties(fiberCore PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FIBERFOAM_LIBBIN})

# ---- unit tests: one GoogleTest executable per tests/unit/<concern>/ --------
enable_testing()
include(GoogleTest)
file(GLOB UNIT_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/unit/*)
foreach(dir ${UNIT_DIRS})
    if(IS_DIRECTORY ${dir})
        get_filename_component(concern ${dir} NAME)
        file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.C)
        if(srcs)
            set(exe unit_${concern})
            add_executable(${exe} ${srcs})
            target_link_libraries(${exe} PRIVATE fiberCore GTest::gtest_main)
            target_include_directories(${exe} PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)
            gtest_discover_tests(${exe} TEST_PREFIX "unit/${concern}/"
                PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
        endif()
    endif()
endforeach()

# ---- benchmarks (timings only; ./Allbench runs them) -----------------------
if(benchmark_FOUND)
    file(GLOB BENCH_SRCS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/benchmarks/*.C)
    foreach(src ${BENCH_SRCS})
        get_filename_component(name ${src} NAME_WE)
        add_executable(bench_${name} ${src})
        target_link_libraries(bench_${name} PRIVATE fiberCore benchmark::benchmark)
        set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
    endforeach()
endif()

# ---- case tests and OpenFOAM-layer tests (need the wmake build) -------------
if(FIBERFOAM_TESTS_CASES AND EXISTS ${CMAKE_SOURCE_DIR}/tests/cases/CMakeLists.txt)
    add_subdirectory(tests/cases)
endif()
