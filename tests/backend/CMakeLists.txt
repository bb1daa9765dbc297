# tests/backend: the Vulkan backend against the CPU reference on lavapipe,
# validation layers on (any message fails a test).
if(NOT TARGET vkc_test_support)
  # The vk tests' fixture (MessageLog, env_flag) when tests/vk is not built.
  add_library(vkc_test_support STATIC ${PROJECT_SOURCE_DIR}/tests/vk/vk_test_fixture.cpp)
  target_link_libraries(vkc_test_support PUBLIC vkc GTest::gtest PRIVATE cca_warnings)
  target_include_directories(vkc_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests/vk)
endif()

add_library(backend_test_support STATIC backend_test_fixture.cpp synthetic_face.cpp)
target_link_libraries(backend_test_support PUBLIC facevk facesynth cca_test_scene vkc_test_support GTest::gtest PRIVATE cca_warnings)
target_include_directories(backend_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/src)
target_compile_definitions(backend_test_support PRIVATE CCA_SHARED_DATA_DIR="${CCA_SHARED_DATA_DIR}")

cca_add_test(backend_device_test SOURCES backend_device_test.cpp LIBS backend_test_support)
cca_add_test(backend_shader_test SOURCES backend_shader_test.cpp LIBS backend_test_support)
cca_add_test(backend_tracking_test SOURCES backend_tracking_test.cpp LIBS backend_test_support)
cca_add_test(backend_profile_test SOURCES backend_profile_test.cpp LIBS backend_test_support)
cca_add_test(backend_batch_test SOURCES backend_batch_test.cpp LIBS backend_test_support)
cca_add_test(backend_subset_test SOURCES backend_subset_test.cpp LIBS backend_test_support)

# --profile FILE.json on the tools, run as a user would.
if(TARGET cca-bench AND TARGET cca-track AND TARGET cca-synth)
  cca_add_test(profile_cli_test SOURCES profile_cli_test.cpp LIBS facetrack nlohmann_json::nlohmann_json)
  target_compile_definitions(profile_cli_test PRIVATE CCA_BENCH_EXE="$<TARGET_FILE:cca-bench>"
    CCA_TRACK_EXE="$<TARGET_FILE:cca-track>" CCA_SYNTH_EXE="$<TARGET_FILE:cca-synth>")
  add_dependencies(profile_cli_test cca-bench cca-track cca-synth)
endif()
cca_add_test(backend_fault_test SOURCES backend_fault_test.cpp LIBS backend_test_support)
