add_executable(cca-bench main.cpp bench_run.cpp)
target_link_libraries(cca-bench PRIVATE tool_common facesynth facevk nlohmann_json::nlohmann_json cca_warnings)
