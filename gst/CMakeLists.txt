# ccatrack, a GStreamer element over the public library (libcca_tracker),
# like the Python module: a front end that is loaded into someone else's
# process, not a command-line tool (tools/) nor a part of the tracker (src/).
# Built as the plugin <build>/gst/libgstccatrack.so (GST_PLUGIN_PATH=<build>/gst)
# and installed into <prefix>/lib/gstreamer-1.0. (GLOBAL: tests/gst links it too.)
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(GSTREAMER IMPORTED_TARGET GLOBAL gstreamer-1.0>=1.20 gstreamer-base-1.0 gstreamer-video-1.0)
endif()
if(NOT GSTREAMER_FOUND)
  if(CCA_BUILD_GSTREAMER STREQUAL "ON")
    message(FATAL_ERROR "CCA_BUILD_GSTREAMER=ON but pkg-config finds no gstreamer-1.0, -base and -video "
                        "(Debian: libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev)")
  endif()
  message(STATUS "ccatrack (GStreamer element): not built, pkg-config finds no gstreamer-1.0 / -video")
  return()
endif()

add_library(gstccatrack MODULE
  face_meta.cpp
  gstccatrack.cpp
  json_lines_file.cpp
  luma.cpp
  shared_tracker.cpp
)
target_link_libraries(gstccatrack PRIVATE cca_tracker PkgConfig::GSTREAMER cca_warnings)
target_compile_definitions(gstccatrack PRIVATE CCA_TRACKER_VERSION="${PROJECT_VERSION}")
file(RELATIVE_PATH plugin_to_libdir "/${CMAKE_INSTALL_LIBDIR}/gstreamer-1.0" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(gstccatrack PROPERTIES
  PREFIX "lib"  # GStreamer looks for gst_plugin_ccatrack_get_desc in libgstccatrack.so
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/gst
  CXX_VISIBILITY_PRESET hidden
  INSTALL_RPATH "$ORIGIN/${plugin_to_libdir}")
if(CCA_INSTALL)
  install(TARGETS gstccatrack LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/gstreamer-1.0 COMPONENT gstreamer)
endif()
