# cmake --install into a temporary prefix, then the stand-alone example
# (examples/track_video) and the Python module used from there alone
# (scripts/check_install.sh says what it checks).
if(CCA_INSTALL AND TARGET cca_tracker_python AND TARGET cca-track AND TARGET cca-synth)
  add_test(NAME install_test COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_install.sh ${CMAKE_BINARY_DIR})
  # It builds the example with two jobs.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set_tests_properties(install_test PROPERTIES PROCESSORS 2 TIMEOUT 600
                       ENVIRONMENT "LP_NUM_THREADS=1;CCA_PYTHON=${Python3_EXECUTABLE}")
endif()
