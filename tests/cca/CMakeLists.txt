# Tests for cca/: each checks against an answer computed independently
# (theory, a direct eigenproblem, CompleteOrthogonalDecomposition, BDCSVD,
# the ridge as a column-pivoting QR least-squares problem). Eigen's reference
# decompositions are compiled once, in cca_test_reference.
add_library(cca_test_reference STATIC reference_decompositions.cpp)
target_link_libraries(cca_test_reference PUBLIC Eigen3::Eigen PRIVATE cca_warnings)
foreach(t spectrum correlation regression regularization options lanczos row_gram ridge)
  cca_add_test(cca_${t}_test NUMERIC SOURCES ${t}_test.cpp LIBS cca cca_test_reference)
endforeach()
