find_package(GTest REQUIRED)
include(GoogleTest)

# One ctest entry per test executable; lavapipe kept to one thread per process
# so that `ctest -j` scales on small CI machines.
function(cca_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main cca_warnings)
  target_compile_definitions(${name} PRIVATE CCA_SHARED_DATA_DIR="${CCA_SHARED_DATA_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1")
endfunction()

# Every test folder, in dependency order (backend reuses vk's fixture). The
# cache variable only picks some; empty means all, so that a new folder is
# never silently left out of an existing build directory.
set(cca_test_folders vk cca shaders src synth tools backend detect api python install)
set(CCA_TEST_MODULES "" CACHE STRING "Test folders to build, e.g. \"cca;src\" (empty: all)")
foreach(module ${cca_test_folders})
  if(CCA_TEST_MODULES STREQUAL "" OR module IN_LIST CCA_TEST_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
