add_executable(cca-soak main.cpp)
target_link_libraries(cca-soak PRIVATE tool_common face_backend_choice facetrack cca_warnings)
