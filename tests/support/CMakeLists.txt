# tests/support: what the test folders share.
#   cca_test_main     the seeded main of every test executable (gtest_main.cpp,
#                     test_seed.h), with GoogleMock.
#   cca_test_support  headers: matchers.h (Eigen and span matchers),
#                     tool_runner.h (a built tool run as a user would).
#   cca_test_scene    face_scene.h: the rendered synthetic face with known state.
add_library(cca_test_main STATIC gtest_main.cpp)
target_include_directories(cca_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cca_test_main PUBLIC GTest::gmock GTest::gtest PRIVATE cca_warnings)

add_library(cca_test_support INTERFACE)
target_include_directories(cca_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cca_test_support INTERFACE GTest::gmock Eigen3::Eigen)

add_library(cca_test_scene STATIC face_scene.cpp)
target_include_directories(cca_test_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/tests/src)
target_link_libraries(cca_test_scene PUBLIC facetrack facesynth PRIVATE cca_warnings)
target_compile_definitions(cca_test_scene PRIVATE CCA_SHARED_DATA_DIR="${CCA_SHARED_DATA_DIR}")
