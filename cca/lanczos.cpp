#include "cca/lanczos.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cca {
namespace {

// A fixed start with a component along every eigenvector almost surely.
Eigen::VectorXd StartVector(Eigen::Index size) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uniform(0.5, 1.5);
  Eigen::VectorXd v(size);
  for (Eigen::Index i = 0; i < size; ++i) {
    v(i) = (i % 2 ? -1.0 : 1.0) * uniform(rng);
  }
  return v.normalized();
}

}  // namespace

void LanczosOptions::Check() const {
  if (!(relative_tolerance > 0.0 && relative_tolerance < 1.0)) {
    std::ostringstream message;
    message << "LanczosOptions::relative_tolerance must be in (0, 1), got "
            << relative_tolerance;
    throw std::invalid_argument(message.str());
  }
  if (max_steps < 1) {
    throw std::invalid_argument(
        "LanczosOptions::max_steps must be >= 1, got " +
        std::to_string(max_steps));
  }
}

LanczosResult largest_eigenvalue(const Eigen::MatrixXd& symmetric,
                                 const LanczosOptions& options) {
  options.Check();
  if (symmetric.rows() != symmetric.cols()) {
    throw std::invalid_argument("largest_eigenvalue: matrix is not square");
  }
  const Eigen::Index size = symmetric.rows();
  LanczosResult out;
  if (size == 0) {
    out.converged = true;
    return out;
  }
  const Eigen::Index steps =
      std::min<Eigen::Index>(size, options.max_steps);
  Eigen::MatrixXd basis(size, steps);
  Eigen::VectorXd alpha(steps), beta(steps);
  basis.col(0) = StartVector(size);
  Eigen::VectorXd w(size);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz;
  for (Eigen::Index j = 0; j < steps; ++j) {
    w.noalias() = symmetric.selfadjointView<Eigen::Lower>() * basis.col(j);
    alpha(j) = basis.col(j).dot(w);
    // Full re-orthogonalization, twice (once is not enough in rounding).
    for (int pass = 0; pass < 2; ++pass) {
      const auto earlier = basis.leftCols(j + 1);
      w.noalias() -= earlier * (earlier.transpose() * w);
    }
    beta(j) = w.norm();
    out.steps = static_cast<int>(j + 1);

    // T_j's eigenpairs: value θ, and the residual ‖K·y − θ·y‖ = β_j·|s_j|
    // of its Ritz vector y, s_j being the last entry of T_j's eigenvector.
    const Eigen::VectorXd diagonal = alpha.head(j + 1);
    const Eigen::VectorXd sub = beta.head(j);
    ritz.computeFromTridiagonal(diagonal, sub, Eigen::ComputeEigenvectors);
    if (ritz.info() != Eigen::Success) {
      throw std::runtime_error(
          "largest_eigenvalue: tridiagonal eigensolver did not converge");
    }
    const double theta = ritz.eigenvalues()(j);
    if (!std::isfinite(theta)) {
      throw std::invalid_argument(
          "largest_eigenvalue: matrix contains NaN or infinity");
    }
    const double residual = beta(j) * std::abs(ritz.eigenvectors()(j, j));
    out.value = std::max(theta, 0.0);
    const double scale = std::max(std::abs(theta), alpha.head(j + 1).cwiseAbs().maxCoeff());
    // β_j ≈ 0: the Krylov space is invariant and θ is exact. A zero matrix
    // ends here at once with θ = 0.
    if (!(beta(j) > 1e-14 * scale) || residual <= options.relative_tolerance * theta) {
      out.converged = true;
      return out;
    }
    if (j + 1 < steps) basis.col(j + 1) = w / beta(j);
  }
  // With every step taken on a matrix of that size the space is the whole
  // space and θ is exact.
  out.converged = steps == size;
  return out;
}

}  // namespace cca
