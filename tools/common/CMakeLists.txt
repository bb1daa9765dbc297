add_library(tool_common INTERFACE)
target_include_directories(tool_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tool_common INTERFACE CLI11::CLI11 facetrack)
