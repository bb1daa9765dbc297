# Face detection for --init auto and re-initialization: a detector interface,
# the dlib HOG detector + 68-landmark shape predictor (only when dlib is found,
# see CCA_WITH_DLIB), the OpenCV Haar cascade (box only), and the function that
# turns a detection into the tracker's InitialFace.
add_library(facedetect STATIC
  auto_init.cpp
  box_pose.cpp
  detector_choice.cpp
  detector_files.cpp
  face_roster.cpp
  haar_detector.cpp
)
target_include_directories(facedetect PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(facedetect PUBLIC facetrack PRIVATE cca_warnings)
if(dlib_FOUND)
  target_sources(facedetect PRIVATE dlib_detector.cpp)
  # This file is dlib's detector and shape predictor instantiated from its
  # headers, third-party code like the libraries we do not instrument:
  # scripts/sanitize.sh compiles it without the sanitizers (at -O2), as
  # instrumented HOG scans made the --init auto tests its slowest by far.
  set(CCA_THIRD_PARTY_TEMPLATE_FLAGS "" CACHE STRING
      "Compile options for our sources that are mostly third-party template code (dlib)")
  set_source_files_properties(dlib_detector.cpp PROPERTIES COMPILE_OPTIONS "${CCA_THIRD_PARTY_TEMPLATE_FLAGS}")
  # Imported targets' include folders are SYSTEM: dlib's headers do not trip -Werror.
  target_link_libraries(facedetect PRIVATE dlib::dlib)
  target_compile_definitions(facedetect PUBLIC CCA_HAVE_DLIB=1)
  message(STATUS "facedetect: dlib ${dlib_VERSION} found: --init auto uses its HOG detector and 68 landmarks")
else()
  message(STATUS "facedetect: no dlib (CCA_WITH_DLIB=${CCA_WITH_DLIB}): --init auto uses the Haar cascade only")
endif()
