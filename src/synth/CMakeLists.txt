# Synthetic face sequences with exact ground truth (cca-synth): one to three
# textured Candide faces rendered over a background along state trajectories.
add_library(facesynth STATIC
  background.cpp
  degradations.cpp
  face_features.cpp
  face_renderer.cpp
  face_texture.cpp
  lighting.cpp
  noise.cpp
  overlay.cpp
  overlay_video.cpp
  paint.cpp
  people.cpp
  person.cpp
  photo_texture.cpp
  scenario.cpp
  scene.cpp
  sequence.cpp
  texture_space.cpp
  trajectory.cpp
  video_output.cpp
  walk.cpp
)
target_include_directories(facesynth PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(facesynth PUBLIC facetrack PRIVATE cca_warnings)
