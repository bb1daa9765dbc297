# Tests for cca/: each checks against an answer computed independently
# (theory, a direct eigenproblem, CompleteOrthogonalDecomposition, BDCSVD,
# the ridge as a column-pivoting QR least-squares problem).
cca_add_test(cca_spectrum_test SOURCES spectrum_test.cpp LIBS cca)
cca_add_test(cca_correlation_test SOURCES correlation_test.cpp LIBS cca)
cca_add_test(cca_regression_test SOURCES regression_test.cpp LIBS cca)
cca_add_test(cca_regularization_test SOURCES regularization_test.cpp LIBS cca)
cca_add_test(cca_options_test SOURCES options_test.cpp LIBS cca)
cca_add_test(cca_lanczos_test SOURCES lanczos_test.cpp LIBS cca)
cca_add_test(cca_row_gram_test SOURCES row_gram_test.cpp LIBS cca)
cca_add_test(cca_ridge_test SOURCES ridge_test.cpp LIBS cca)
