# Tests for cca/: each checks against an answer computed independently
# (theory, a direct eigenproblem, CompleteOrthogonalDecomposition, BDCSVD,
# the ridge as a column-pivoting QR least-squares problem).
foreach(t spectrum correlation regression regularization options lanczos row_gram ridge)
  cca_add_test(cca_${t}_test SOURCES ${t}_test.cpp LIBS cca)
endforeach()
