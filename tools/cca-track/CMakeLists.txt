add_executable(cca-track main.cpp)
target_link_libraries(cca-track PRIVATE tool_common facesynth cca_warnings)
