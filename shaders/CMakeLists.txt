# shaders: the face tracker's GLSL compute shaders, compiled at build time into
# headers in the build tree (vkc_add_shader_header) and wrapped in the
# face_shaders library, which exposes them as SPIR-V spans (face_shaders.h)
# with their shared interface (face_interface.h, read by GLSL and C++) and the
# C++ side's binding table (face_bindings.h).
add_library(face_shaders STATIC face_shaders.cpp)
target_include_directories(face_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# face_bindings.h states descriptor types and formats in Vulkan's words.
target_link_libraries(face_shaders PUBLIC Vulkan::Headers PRIVATE cca_warnings)

set(FACE_SHADER_INCLUDES
  ${CMAKE_CURRENT_SOURCE_DIR}/face_interface.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sfi_sample.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/block_sum.glsl)
foreach(kernel solve stats reduce update_reference warp step commit finish)
  vkc_add_shader_header(face_shaders ${kernel}_spv.h ${kernel}_spv ${kernel}.comp
                        INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                        DEPENDS ${FACE_SHADER_INCLUDES})
endforeach()
