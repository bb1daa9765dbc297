# Command-line tests: run the built tools as a user would.
if(TARGET cca-synth)
  cca_add_test(cca_synth_cli_test SOURCES cca_synth_cli_test.cpp LIBS facetrack)
  target_compile_definitions(cca_synth_cli_test PRIVATE CCA_SYNTH_EXE="$<TARGET_FILE:cca-synth>")
  add_dependencies(cca_synth_cli_test cca-synth)
endif()
