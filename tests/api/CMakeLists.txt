# The public C++ API as an outside user sees it: only include/cca_tracker/
# and libcca_tracker (no internal header), on videos made by cca-synth.
if(TARGET cca_tracker)
  cca_add_tool_test(api_test SOURCES api_test.cpp LIBS cca_tracker opencv_videoio TOOLS cca-synth)
endif()
# track_video with several faces and --init auto against cca-track's TRACK.csv.
if(TARGET cca_tracker)
  cca_add_tool_test(api_video_faces_test SOURCES video_faces_test.cpp LIBS cca_tracker opencv_videoio
                    TOOLS cca-synth cca-track)
endif()
