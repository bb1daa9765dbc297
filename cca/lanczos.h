#pragma once

// The largest eigenvalue of a symmetric positive semi-definite matrix by the
// Lanczos method, for the ridge's λ = ridge·σ_max² without an
// eigendecomposition (cca/regression.h).
//
// Each step costs one product with the matrix (m² flops) and a full
// re-orthogonalization against the earlier Lanczos vectors (so that rounding
// never brings back converged directions as spurious copies). The largest
// Ritz value never exceeds λ_max and converges to it first; the loop stops
// when its residual bound β·|s| (cca/lanczos.cpp) falls below
// relative_tolerance times it, or when the Krylov space is invariant.

#include <Eigen/Core>

namespace cca {

struct LanczosOptions {
  // Stop when the Ritz pair's residual norm is below this times the value:
  // the value is then within that relative distance of an eigenvalue.
  double relative_tolerance = 1e-10;
  // At most this many steps (capped at the matrix size, where the Krylov
  // space is the whole space and the value is exact).
  int max_steps = 64;

  // Throws std::invalid_argument naming the offending field.
  void Check() const;
};

struct LanczosResult {
  double value = 0;      // the largest Ritz value: ≤ λ_max, 0 for a zero matrix
  int steps = 0;         // matrix products taken
  bool converged = false;  // the residual bound was met (or the space was invariant)
};

// Reads only the lower triangle of `symmetric`. The start vector is a fixed
// pseudo-random one, so the result is deterministic. Throws
// std::invalid_argument on a non-square matrix or bad options.
LanczosResult largest_eigenvalue(const Eigen::MatrixXd& symmetric,
                                 const LanczosOptions& options = {});

}  // namespace cca
