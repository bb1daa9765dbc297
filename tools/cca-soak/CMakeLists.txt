add_executable(cca-soak main.cpp)
target_link_libraries(cca-soak PRIVATE tool_common facevk facetrack cca_warnings)
