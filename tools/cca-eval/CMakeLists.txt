add_executable(cca-eval main.cpp)
target_link_libraries(cca-eval PRIVATE tool_common nlohmann_json::nlohmann_json cca_warnings)
