foreach(t model model_locator geometry sfi training_memory)
  cca_add_test(${t}_test SOURCES ${t}_test.cpp LIBS facetrack)
endforeach()
cca_add_test(tracker_test SOURCES tracker_test.cpp LIBS cca_test_scene)
cca_add_test(render_warp_test SOURCES render_warp_test.cpp LIBS facetrack facesynth)
cca_add_test(init_json_test SOURCES init_json_test.cpp LIBS facetrack)
cca_add_test(loss_recovery_test SOURCES loss_recovery_test.cpp LIBS facetrack facesynth)
cca_add_test(warp_avx2_test SOURCES warp_avx2_test.cpp LIBS facetrack)
cca_add_test(thread_pool_test SOURCES thread_pool_test.cpp LIBS facetrack)
# The threaded/AVX2 CPU backend on many streams of synthetic trained faces
# (tests/backend's synthetic_face, which needs no Vulkan).
cca_add_test(cpu_backend_threads_test SOURCES cpu_backend_threads_test.cpp
             ${PROJECT_SOURCE_DIR}/tests/backend/synthetic_face.cpp LIBS facetrack)
target_include_directories(cpu_backend_threads_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/backend)
# The CPU backend's whole frames against the single passes.
cca_add_test(whole_frame_test SOURCES whole_frame_test.cpp
             ${PROJECT_SOURCE_DIR}/tests/backend/synthetic_face.cpp LIBS facetrack)
target_include_directories(whole_frame_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/backend)
cca_add_test(training_set_test SOURCES training_set_test.cpp LIBS facetrack facesynth)
cca_add_test(photometric_test NUMERIC SOURCES photometric_test.cpp LIBS facetrack facesynth)
cca_add_test(landmark_sequence_fit_test SOURCES landmark_sequence_fit_test.cpp LIBS facetrack)
cca_add_test(frame_source_test SOURCES frame_source_test.cpp LIBS facetrack)
cca_add_test(track_output_test SOURCES track_output_test.cpp LIBS facetrack nlohmann_json::nlohmann_json)
# Training beside tracking, and batches of some streams (tests/backend's FaceScene).
cca_add_test(async_training_test SOURCES async_training_test.cpp LIBS cca_test_scene)
target_include_directories(async_training_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
cca_add_test(track_jsonl_test SOURCES track_jsonl_test.cpp LIBS facetrack nlohmann_json::nlohmann_json)
