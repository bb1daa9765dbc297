# cca: Eigen-only statistics (CCA and the tracker's regression matrix G).
# Knows nothing about faces, Vulkan or src/; includes only cca/ and Eigen.
add_library(cca STATIC
  centered_products.cpp
  correlation.cpp
  lanczos.cpp
  options.cpp
  regression.cpp
  regression_model.cpp
  ridge.cpp
  row_gram.cpp
  spectrum.cpp
)
target_include_directories(cca PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cca PUBLIC Eigen3::Eigen PRIVATE cca_warnings)
