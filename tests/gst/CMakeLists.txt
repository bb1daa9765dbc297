# The GStreamer element in gst-launch-1.0 pipelines (GST_PLUGIN_PATH at the
# build tree) against cca-track's TRACK.csv on videos made by cca-synth.
if(TARGET gstccatrack AND TARGET cca-track AND TARGET cca-synth)
  find_program(GST_LAUNCH gst-launch-1.0)
  find_program(FFMPEG ffmpeg)
  if(NOT GST_LAUNCH OR NOT FFMPEG)
    message(STATUS "gst_test: not added (needs gst-launch-1.0, Debian gstreamer1.0-tools, and ffmpeg)")
    return()
  endif()
  cca_add_test(luma_test SOURCES luma_test.cpp ${PROJECT_SOURCE_DIR}/gst/luma.cpp LIBS cca_tracker)
  target_include_directories(luma_test PRIVATE ${PROJECT_SOURCE_DIR}/gst)
  cca_add_test(shared_tracker_test SOURCES shared_tracker_test.cpp ${PROJECT_SOURCE_DIR}/gst/shared_tracker.cpp
               LIBS cca_tracker opencv_videoio opencv_imgproc)
  target_include_directories(shared_tracker_test PRIVATE ${PROJECT_SOURCE_DIR}/gst)
  target_compile_definitions(shared_tracker_test PRIVATE CCA_SYNTH_EXE="$<TARGET_FILE:cca-synth>")
  add_dependencies(shared_tracker_test cca-synth)
  cca_add_test(face_meta_test SOURCES face_meta_test.cpp LIBS PkgConfig::GSTREAMER nlohmann_json::nlohmann_json)
  target_compile_definitions(face_meta_test PRIVATE CCA_GST_PLUGIN_FILE="$<TARGET_FILE:gstccatrack>"
                             CCA_SYNTH_EXE="$<TARGET_FILE:cca-synth>" FFMPEG_EXE="${FFMPEG}")
  add_dependencies(face_meta_test gstccatrack cca-synth)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME gst_test
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_ccatrack.py)
  set_tests_properties(gst_test PROPERTIES TIMEOUT 180 ENVIRONMENT
    "GST_PLUGIN_PATH=$<TARGET_FILE_DIR:gstccatrack>;GST_LAUNCH=${GST_LAUNCH};FFMPEG=${FFMPEG};CCA_TRACK_EXE=$<TARGET_FILE:cca-track>;CCA_SYNTH_EXE=$<TARGET_FILE:cca-synth>;LP_NUM_THREADS=1")
endif()
