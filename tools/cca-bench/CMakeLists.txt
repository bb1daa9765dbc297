add_executable(cca-bench main.cpp bench_run.cpp bench_sequence.cpp frame_feeder.cpp startup_bench.cpp)
target_link_libraries(cca-bench PRIVATE tool_common facefaces tool_profile facesynth facevk nlohmann_json::nlohmann_json cca_warnings)
