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

set(CCA_TEST_MODULES "vk;cca;src;synth;tools;backend;detect" CACHE STRING "Test folders to build (all by default)")
foreach(module ${CCA_TEST_MODULES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
