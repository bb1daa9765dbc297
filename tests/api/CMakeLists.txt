# The public C++ API as an outside user sees it: only include/cca_tracker/
# and libcca_tracker (no internal header), on videos made by cca-synth.
if(TARGET cca_tracker AND TARGET cca-synth)
  cca_add_test(api_test SOURCES api_test.cpp LIBS cca_tracker opencv_videoio)
  target_compile_definitions(api_test PRIVATE CCA_SYNTH_EXE="$<TARGET_FILE:cca-synth>")
  add_dependencies(api_test cca-synth)
endif()
