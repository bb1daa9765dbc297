find_package(benchmark REQUIRED)
add_executable(cca-microbench main.cpp training_bench.cpp)
target_link_libraries(cca-microbench PRIVATE facetrack benchmark::benchmark cca_warnings)
