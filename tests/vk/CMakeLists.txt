# tests/vk: the Vulkan runtime on lavapipe, validation layers on.
set(VK_TEST_SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders)

add_library(vkc_test_support STATIC vk_test_fixture.cpp)
target_link_libraries(vkc_test_support PUBLIC vkc GTest::gtest PRIVATE cca_warnings)
target_include_directories(vkc_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${VK_TEST_SHADER_DIR})

cca_add_test(vk_device_test SOURCES vk_device_test.cpp LIBS vkc_test_support)
cca_add_test(vk_error_test SOURCES vk_error_test.cpp LIBS vkc_test_support)
cca_add_test(vk_raii_test SOURCES vk_raii_test.cpp LIBS vkc_test_support)
cca_add_test(vk_compute_test SOURCES vk_compute_test.cpp LIBS vkc_test_support)
cca_add_test(vk_fault_injection_test SOURCES vk_fault_injection_test.cpp LIBS vkc_test_support)

vkc_add_shader_header(vk_compute_test axpby_spv.h axpby_spv ${VK_TEST_SHADER_DIR}/axpby.comp
                      INCLUDE_DIRS ${VK_TEST_SHADER_DIR}
                      DEPENDS ${VK_TEST_SHADER_DIR}/axpby_interface.h)
vkc_add_shader_header(vk_compute_test reduce_sum_spv.h reduce_sum_spv ${VK_TEST_SHADER_DIR}/reduce_sum.comp
                      INCLUDE_DIRS ${VK_TEST_SHADER_DIR}
                      DEPENDS ${VK_TEST_SHADER_DIR}/reduce_interface.h)
# The error and RAII tests need a real shader for pipelines and hazards.
vkc_add_shader_header(vk_error_test reduce_sum_spv.h reduce_sum_spv ${VK_TEST_SHADER_DIR}/reduce_sum.comp
                      INCLUDE_DIRS ${VK_TEST_SHADER_DIR})
vkc_add_shader_header(vk_raii_test reduce_sum_spv.h reduce_sum_spv ${VK_TEST_SHADER_DIR}/reduce_sum.comp
                      INCLUDE_DIRS ${VK_TEST_SHADER_DIR})
