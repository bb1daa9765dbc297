add_executable(cca-track main.cpp backend_choice.cpp initial_face.cpp)
target_link_libraries(cca-track PRIVATE tool_common tool_profile facedetect facesynth facevk cca_warnings)
