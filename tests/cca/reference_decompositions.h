#pragma once
// Eigen's own decompositions as the independent answers the cca tests check
// against. They are compiled once, in reference_decompositions.cpp: BDCSVD
// and the QR solvers are among Eigen's slowest templates to instantiate
// (a minute per test file, more under the sanitizers).

#include <Eigen/Core>

namespace cca_test {

// Singular values of `a`, largest first (BDCSVD).
Eigen::VectorXd SingularValues(const Eigen::MatrixXd& a);
// Eigenvalues of the symmetric `m`, smallest first (SelfAdjointEigenSolver).
Eigen::VectorXd SymmetricEigenvalues(const Eigen::MatrixXd& m);
// argmin ‖a·x − b‖ for a full-column-rank `a` (column-pivoting QR).
Eigen::MatrixXd LeastSquares(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);
// a⁺·b, the minimum-norm least-squares solution (complete orthogonal decomposition).
Eigen::MatrixXd MinimumNormSolve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);
// rows × cols with orthonormal columns: the Q of a Householder QR of `a` (cols <= rows).
Eigen::MatrixXd OrthonormalColumns(const Eigen::MatrixXd& a);

}  // namespace cca_test
