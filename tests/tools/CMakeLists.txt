# Command-line tests: run the built tools as a user would.
cca_add_tool_test(cca_synth_cli_test SOURCES cca_synth_cli_test.cpp LIBS facetrack TOOLS cca-synth)
cca_add_tool_test(cca_track_cli_test SOURCES cca_track_cli_test.cpp LIBS facetrack TOOLS cca-track cca-synth cca-eval)
# Bad videos (truncated, empty, changing size, colour, 16-bit) and Vulkan
# failures (no device, unknown device) as cca-track users meet them.
foreach(test video_input_test cca_track_vulkan_cli_test)
  cca_add_tool_test(${test} SOURCES ${test}.cpp LIBS facetrack TOOLS cca-track cca-synth)
endforeach()
# scripts/fetch_model.sh (setup.sh's first step) in a fake source tree with no ../shared.
cca_add_test(fetch_model_test SOURCES fetch_model_test.cpp LIBS facetrack)
target_compile_definitions(fetch_model_test PRIVATE CCA_FETCH_MODEL_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/fetch_model.sh")
# --version on every tool built on tools/common's main, cca-track --list-devices.
if(TARGET cca-track)
  cca_add_test(tool_info_cli_test SOURCES tool_info_cli_test.cpp)
  set(tool_exes "")
  foreach(tool cca-track cca-synth cca-eval cca-landmarks cca-soak cca-bench)
    if(TARGET ${tool})
      list(APPEND tool_exes "$<TARGET_FILE:${tool}>")
      add_dependencies(tool_info_cli_test ${tool})
    endif()
  endforeach()
  list(JOIN tool_exes "," tool_exes)
  target_compile_definitions(tool_info_cli_test PRIVATE CCA_TOOL_EXES="${tool_exes}"
    CCA_TRACK_EXE="$<TARGET_FILE:cca-track>" CCA_PROJECT_VERSION="${PROJECT_VERSION}")
endif()
# scripts/gpu-bench.sh on lavapipe, so that the GPU machine's one command keeps working.
if(TARGET cca-bench)
  add_test(NAME gpu_bench_script_test
           COMMAND bash -c "out=$(mktemp -d) && trap 'rm -rf \"$out\"' EXIT && \
CCA_BUILD_DIR='${CMAKE_BINARY_DIR}' '${PROJECT_SOURCE_DIR}/scripts/gpu-bench.sh' --device llvmpipe --streams 1,2 \
--frames 2 --skip-tests --no-build --out \"$out\" && test -s \"$out\"/bench-*.json && test -s \"$out\"/throughput-*.png")
  set_tests_properties(gpu_bench_script_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1")
endif()
# Image folders and patterns, a video served over TCP, JSON lines while it
# plays, Ctrl-C on a live run, and one broken input among three.
cca_add_tool_test(cca_track_sources_test SOURCES cca_track_sources_test.cpp LIBS facetrack nlohmann_json::nlohmann_json
                  TOOLS cca-track cca-synth)
