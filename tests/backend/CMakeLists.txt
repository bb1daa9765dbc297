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

foreach(t device shader tracking profile batch subset fault)
  cca_add_test(backend_${t}_test SOURCES backend_${t}_test.cpp LIBS backend_test_support)
endforeach()

# --profile FILE.json on the tools, run as a user would.
cca_add_tool_test(profile_cli_test SOURCES profile_cli_test.cpp LIBS facetrack nlohmann_json::nlohmann_json
                  TOOLS cca-bench cca-track cca-synth)
