# The face tracker library: model, geometry, SFI warp, training, tracking and
# the backends. Uses vk/ and cca/; neither of those uses it. The folders and
# the one way their includes run: docs/ARCHITECTURE.md (listed here bottom up).
add_library(facetrack STATIC
  geometry/pose.cpp
  model/candide_model.cpp
  model/face_geometry.cpp
  model/mesh_orientation.cpp
  model/model_locator.cpp
  model/wfm_parser.cpp
  io/atomic_file.cpp
  io/capture_source.cpp
  io/decode_ahead.cpp
  io/frame_source.cpp
  io/image_source.cpp
  io/init_json.cpp
  io/track_csv.cpp
  io/track_jsonl.cpp
  io/video.cpp
  io/video_file_source.cpp
  sfi/patch_maps.cpp
  sfi/sfi_layout.cpp
  sfi/sfi_regions.cpp
  sfi/sfi_sampler.cpp
  sfi/warp.cpp
  sfi/warp_avx2.cpp
  train/photometric.cpp
  train/region_visibility.cpp
  train/stages.cpp
  train/tracker_options.cpp
  train/trained_face.cpp
  train/training_grid.cpp
  train/training_set.cpp
  backend/cpu_backend.cpp
  backend/cpu_backend_options.cpp
  backend/single_pass_batches.cpp
  backend/thread_pool.cpp
  backend/tracking_backend.cpp
  track/loss_check.cpp
  track/multi_tracker.cpp
  track/photometric_backend.cpp
  track/tracker.cpp
  track/training_memory.cpp
  track/training_workers.cpp
  init/init_fit.cpp
  init/landmark_sequence_fit.cpp
  eval/track_metrics.cpp
)
target_include_directories(facetrack PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
# The AVX2 warp must round as the scalar reference does (same valid set, same
# values): no multiply-add contracted into an FMA in either, whatever -march.
# The AVX2 kernels get their instruction set from a function attribute, not
# from flags here (sfi/warp_avx2.cpp says why).
set_source_files_properties(sfi/warp.cpp sfi/warp_avx2.cpp sfi/patch_maps.cpp model/face_geometry.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(facetrack PUBLIC cca Eigen3::Eigen ${OpenCV_LIBS} Threads::Threads PRIVATE nlohmann_json::nlohmann_json cca_warnings)
target_include_directories(facetrack SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# Only the model locator needs the build's paths: a define on it alone keeps
# every other object independent of where the tree is checked out.
set_source_files_properties(model/model_locator.cpp PROPERTIES COMPILE_DEFINITIONS
  "CCA_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";CCA_INSTALL_DATADIR=\"${CMAKE_INSTALL_PREFIX}/share/cca-tracker\"")

add_subdirectory(synth)
add_subdirectory(backend/vulkan)
add_subdirectory(detect)
add_subdirectory(faces)
add_subdirectory(api)
