# The public C++ API (include/cca_tracker/, namespace cca_tracker): a facade
# over the tracker that keeps every internal header out of sight (pimpl).
# Built as the shared library libcca_tracker (CcaTracker::tracker), with the
# internal static libraries linked in and only the public symbols exported, so
# that users link one library and need only OpenCV's core headers.

# --backend cpu|vulkan|auto, shared by cca-track and the API.
add_library(face_backend_choice STATIC backend_choice.cpp)
target_link_libraries(face_backend_choice PUBLIC facevk PRIVATE cca_warnings)

add_library(cca_tracker SHARED
  formats.cpp
  frames.cpp
  model.cpp
  options.cpp
  results.cpp
  sources.cpp
  start.cpp
  start_resolver.cpp
  tracker.cpp
  tracker_core.cpp
  types.cpp
  video.cpp
)
add_library(CcaTracker::tracker ALIAS cca_tracker)

include(GenerateExportHeader)
set(api_generated_dir ${CMAKE_CURRENT_BINARY_DIR}/include)
generate_export_header(cca_tracker BASE_NAME CCA_TRACKER EXPORT_MACRO_NAME CCA_TRACKER_API
                       EXPORT_FILE_NAME ${api_generated_dir}/cca_tracker/export.h)
set(api_header_dir ${PROJECT_SOURCE_DIR}/include/cca_tracker)
# A file set puts its base folders on the include path while building and the
# installed include folder in the exported target (never the source tree).
target_sources(cca_tracker PUBLIC FILE_SET HEADERS
  BASE_DIRS ${PROJECT_SOURCE_DIR}/include ${api_generated_dir}
  FILES
    ${api_header_dir}/cca_tracker.h
    ${api_header_dir}/formats.h
    ${api_header_dir}/model.h
    ${api_header_dir}/options.h
    ${api_header_dir}/sources.h
    ${api_header_dir}/start.h
    ${api_header_dir}/tracker.h
    ${api_header_dir}/types.h
    ${api_header_dir}/version.h
    ${api_header_dir}/video.h
    ${api_generated_dir}/cca_tracker/export.h)
target_compile_features(cca_tracker PUBLIC cxx_std_20)  # std::span in tracker.h
target_link_libraries(cca_tracker PUBLIC opencv_core PRIVATE face_backend_choice facefaces facetrack cca_warnings)
target_compile_definitions(cca_tracker PRIVATE CCA_TRACKER_VERSION="${PROJECT_VERSION}")
set_target_properties(cca_tracker PROPERTIES
  EXPORT_NAME tracker
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}  # 0.x: minor versions may break
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# The internal libraries' symbols stay local to libcca_tracker.
target_link_options(cca_tracker PRIVATE LINKER:--exclude-libs,ALL LINKER:--no-undefined)

if(CCA_INSTALL)
  include(CMakePackageConfigHelpers)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/CcaTracker)
  install(TARGETS cca_tracker EXPORT CcaTrackerTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library NAMELINK_COMPONENT development
    FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
  install(EXPORT CcaTrackerTargets NAMESPACE CcaTracker:: DESTINATION ${config_dir} COMPONENT development)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/CcaTrackerConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/CcaTrackerConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CcaTrackerConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CcaTrackerConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/CcaTrackerConfigVersion.cmake
    DESTINATION ${config_dir} COMPONENT development)
  # pkg-config: paths relative to the .pc file, so that any --prefix works.
  file(RELATIVE_PATH pc_to_prefix "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" pc_to_prefix "${pc_to_prefix}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/cca-tracker.pc.in ${CMAKE_CURRENT_BINARY_DIR}/cca-tracker.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cca-tracker.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
    COMPONENT development)
endif()
