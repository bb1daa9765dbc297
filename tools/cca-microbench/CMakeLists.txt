find_package(benchmark REQUIRED)
add_executable(cca-microbench main.cpp)
target_link_libraries(cca-microbench PRIVATE facetrack benchmark::benchmark cca_warnings)
