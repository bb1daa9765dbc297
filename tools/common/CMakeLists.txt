add_library(tool_common INTERFACE)
target_include_directories(tool_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tool_common INTERFACE CLI11::CLI11 facetrack)
# --version of every tool: common/version.h, generated in the build tree.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.h @ONLY)
target_include_directories(tool_common INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# --profile FILE.json for the tools that track on the Vulkan backend.
add_library(tool_profile STATIC shader_profile_output.cpp)
target_link_libraries(tool_profile PUBLIC tool_common facevk nlohmann_json::nlohmann_json PRIVATE cca_warnings)
