# The Python module from the build tree, under pytest (Debian python3-pytest),
# against cca-track's own CSV on videos made by cca-synth; and the Dask front
# end (python3 -m cca_tracker.distributed) on a loopback cluster.
if(TARGET cca_tracker_python AND TARGET cca-track AND TARGET cca-synth)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(python_test_env
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CCA_TRACK_EXE=$<TARGET_FILE:cca-track>;CCA_SYNTH_EXE=$<TARGET_FILE:cca-synth>;LP_NUM_THREADS=1")
  add_test(NAME python_test
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_cca_tracker.py)
  set_tests_properties(python_test PROPERTIES ENVIRONMENT "${python_test_env}")
  # Skipped (not failed) by pytest where python3-distributed is missing.
  add_test(NAME distributed_test
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_distributed.py)
  set_tests_properties(distributed_test PROPERTIES ENVIRONMENT "${python_test_env}" TIMEOUT 180)
endif()
