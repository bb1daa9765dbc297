add_executable(cca-track main.cpp backend_choice.cpp)
target_link_libraries(cca-track PRIVATE tool_common facesynth facevk cca_warnings)
