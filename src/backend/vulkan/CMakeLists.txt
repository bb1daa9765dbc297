# facevk: the Vulkan compute backend (shaders in shaders/). facetrack stays
# free of Vulkan; tools and tests that want this backend link facevk.
add_library(facevk STATIC
  binding_sets.cpp
  face_passes.cpp
  face_pipelines.cpp
  frame_store.cpp
  growable_buffer.cpp
  resident_streams.cpp
  shader_profile.cpp
  stream_geometry.cpp
  face_batch.cpp
  vulkan_backend.cpp
  vulkan_context.cpp
)
target_link_libraries(facevk PUBLIC facetrack vkc face_shaders PRIVATE cca_warnings)
