add_executable(cca-track main.cpp backend_choice.cpp device_list.cpp)
target_link_libraries(cca-track PRIVATE tool_common tool_init tool_profile facesynth facevk cca_warnings)
