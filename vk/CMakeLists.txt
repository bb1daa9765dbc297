# vk: a small Vulkan-compute runtime (C API, namespace vkc). Knows nothing
# about faces; used by src/ and tested in tests/vk/.

# vkc_add_shader_header(<target> <header_name> <symbol> <source.comp>
#                       [INCLUDE_DIRS dirs...] [DEPENDS files...])
#
# Compiles <source.comp> at build time with
#   glslangValidator -V --target-env vulkan1.1 --vn <symbol>
# into ${CMAKE_CURRENT_BINARY_DIR}/shaders_generated/<header_name>, which
# defines `const uint32_t <symbol>[]` (include <cstdint> first), and puts
# that folder on <target>'s include path. Rebuilds when the source, any
# file it #includes (glslang's depfile) or any DEPENDS file changes.
# SPIR-V never enters the source tree, and nothing compiles at run time.
function(vkc_add_shader_header target header_name symbol source)
  cmake_parse_arguments(PARSE_ARGV 4 ARG "" "" "INCLUDE_DIRS;DEPENDS")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "vkc_add_shader_header: unexpected arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT Vulkan_GLSLANG_VALIDATOR_EXECUTABLE)
    message(FATAL_ERROR "vkc_add_shader_header: glslangValidator not found "
                        "(find_package(Vulkan COMPONENTS glslangValidator))")
  endif()
  get_filename_component(source_abs "${source}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/shaders_generated")
  set(header "${out_dir}/${header_name}")
  set(include_flags "")
  foreach(dir IN LISTS ARG_INCLUDE_DIRS)
    get_filename_component(dir_abs "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND include_flags "-I${dir_abs}")
  endforeach()
  set(depends_abs "")
  foreach(dep IN LISTS ARG_DEPENDS)
    get_filename_component(dep_abs "${dep}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND depends_abs "${dep_abs}")
  endforeach()
  # Several targets of one directory may share a header: one rule, many users.
  get_property(known_source GLOBAL PROPERTY "VKC_SHADER_SOURCE_OF_${header}")
  if(known_source)
    if(NOT known_source STREQUAL source_abs)
      message(FATAL_ERROR "vkc_add_shader_header: ${header} is already generated from ${known_source}")
    endif()
    target_sources(${target} PRIVATE "${header}")
    target_include_directories(${target} PRIVATE "${out_dir}")
    return()
  endif()
  set_property(GLOBAL PROPERTY "VKC_SHADER_SOURCE_OF_${header}" "${source_abs}")
  add_custom_command(
    OUTPUT "${header}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${out_dir}"
    COMMAND "${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE}" -V --target-env vulkan1.1
            --vn "${symbol}" ${include_flags} --depfile "${header}.d"
            -o "${header}" "${source_abs}"
    DEPENDS "${source_abs}" ${depends_abs}
    DEPFILE "${header}.d"
    COMMENT "Compiling shader ${source} -> ${header_name}"
    VERBATIM)
  target_sources(${target} PRIVATE "${header}")
  target_include_directories(${target} PRIVATE "${out_dir}")
endfunction()

add_library(vkc STATIC
  buffer.cpp
  buffer_view.cpp
  command_buffer.cpp
  command_pool.cpp
  compute_pipeline.cpp
  debug_utils.cpp
  descriptor_pool.cpp
  descriptor_set.cpp
  descriptor_set_layout.cpp
  device.cpp
  error.cpp
  fence.cpp
  instance.cpp
  log.cpp
  memory.cpp
  physical_device.cpp
  pipeline_layout.cpp
  query_pool.cpp
  quirks.cpp
  shader_module.cpp
  testing.cpp
  transfer.cpp)
target_include_directories(vkc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vkc PUBLIC Vulkan::Vulkan PRIVATE cca_warnings)
