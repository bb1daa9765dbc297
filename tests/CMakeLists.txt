find_package(GTest REQUIRED)
include(GoogleTest)

# One ctest entry per test, named <folder>/<Suite>.<Test> (e.g.
# vk/RaiiTest.DeviceAndInstanceMove), listed when ctest runs (PRE_TEST: the
# build never runs a test executable). Each runs in its own process, so a
# fixture built once per executable is built once per test: keep such setup
# cheap or cached (tests/src/test_data.h). Each test is labelled with its
# executable's name (`ctest -L tracker_test`). lavapipe is kept to one thread per
# process so that `ctest -j` scales on small CI machines.
#
# With CCA_TEST_PER_CASE off (scripts/sanitize.sh) each executable is one
# entry, <folder>/<executable>, running all its tests in one process: under
# the sanitizers a process costs seconds before its first test (the runtime,
# OpenCV's hundred libraries, the leak check at exit), which per case was a
# sixth of the suite's time.
option(CCA_TEST_PER_CASE "One ctest entry per GoogleTest case (off: one per test executable)" ON)
#
# NUMERIC marks a test whose own code does heavy arithmetic (Eigen references,
# header-inlined library maths): it keeps the build's optimization when
# CCA_FRONT_END_FLAGS (-O0 under the sanitizers) would make it 4-10x slower.
function(cca_add_test name)
  cmake_parse_arguments(T "NUMERIC" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(NOT T_NUMERIC)
    target_compile_options(${name} PRIVATE ${CCA_FRONT_END_FLAGS})
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} cca_test_main cca_test_support cca_warnings)
  target_compile_definitions(${name} PRIVATE CCA_SHARED_DATA_DIR="${CCA_SHARED_DATA_DIR}")
  get_filename_component(folder "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  if(CCA_TEST_PER_CASE)
    gtest_discover_tests(${name} TEST_PREFIX "${folder}/" DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1" LABELS ${name})
  else()
    add_test(NAME ${folder}/${name} COMMAND ${name})
    set_tests_properties(${folder}/${name} PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1" LABELS ${name})
  endif()
endfunction()

# A test that runs built tools as a user would: each of TOOLS (cca-track,
# cca-synth, ...) must be built, becomes a dependency and a define with its
# path (cca-track: CCA_TRACK_EXE); without one of them there is no test.
function(cca_add_tool_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;TOOLS" ${ARGN})
  foreach(tool ${T_TOOLS})
    if(NOT TARGET ${tool})
      return()
    endif()
  endforeach()
  cca_add_test(${name} SOURCES ${T_SOURCES} LIBS ${T_LIBS})
  foreach(tool ${T_TOOLS})
    string(REGEX REPLACE "^cca-" "" short "${tool}")
    string(TOUPPER "${short}" short)
    target_compile_definitions(${name} PRIVATE CCA_${short}_EXE="$<TARGET_FILE:${tool}>")
    add_dependencies(${name} ${tool})
  endforeach()
endfunction()

add_subdirectory(support)

# Every test folder, in dependency order (backend reuses vk's fixture). The
# cache variable only picks some; empty means all, so that a new folder is
# never silently left out of an existing build directory.
set(cca_test_folders structure vk cca shaders src synth tools backend detect api python gst install)
set(CCA_TEST_MODULES "" CACHE STRING "Test folders to build, e.g. \"cca;src\" (empty: all)")
foreach(module ${cca_test_folders})
  if(CCA_TEST_MODULES STREQUAL "" OR module IN_LIST CCA_TEST_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
