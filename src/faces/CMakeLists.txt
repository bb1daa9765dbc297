# The faces of one frame source over time (a start, new faces found every
# few frames, ids that last, rows per face and frame), shared by cca-track
# and the library's track_video; and the --init that starts them.
add_library(facefaces STATIC
  initial_faces.cpp
  source_faces.cpp
)
target_include_directories(facefaces PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(facefaces PUBLIC facedetect PRIVATE cca_warnings)
