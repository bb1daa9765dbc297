# Thin command-line front ends over src/. Each tool lives in its own folder.
add_subdirectory(common)
file(GLOB tool_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/cca-*)
foreach(dir ${tool_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
