# The Python module from the build tree, under pytest (Debian python3-pytest),
# against cca-track's own CSV on videos made by cca-synth.
if(TARGET cca_tracker_python AND TARGET cca-track AND TARGET cca-synth)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME python_test
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_test PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CCA_TRACK_EXE=$<TARGET_FILE:cca-track>;CCA_SYNTH_EXE=$<TARGET_FILE:cca-synth>;LP_NUM_THREADS=1")
endif()
