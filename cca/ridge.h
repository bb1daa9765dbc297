#pragma once

// The ridge fit of cca/regression.h (RegressionSolver::kRidgeCholesky)
// without an eigendecomposition. For A1 = X − 1·μ (m×n) and A2 (m×p):
//   wide (m ≤ n): G = A1ᵀ·(A1·A1ᵀ + λI)⁻¹·A2     (one m×m Cholesky)
//   tall (m > n): G = (A1ᵀ·A1 + λI)⁻¹·A1ᵀ·A2     (one n×n Cholesky)
// with λ = ridge·σ_max², σ_max² being the Gram's largest eigenvalue from a
// few Lanczos steps (cca/lanczos.h). Both are the same matrix (Aᵀ(AAᵀ + λI)⁻¹
// = (AᵀA + λI)⁻¹Aᵀ) and, written in A1's SVD, V1·diag(σ/(σ² + λ))·U1ᵀ·A2:
// the spectral solver's G with weight_by_correlation, except that directions
// under its relative_tolerance are kept here with their tiny weight
// σ/(σ² + λ) ≤ tolerance/(ridge·σ_max) instead of being cut.
//
// Why it is accurate: λ ≥ ridge·‖Gram‖, so the Gram + λI has condition number
// at most 1 + 1/ridge (1001 for the tracker's 1e-3) whatever A1's spectrum,
// and Cholesky loses no more than that factor on ε; no small singular value
// has to be resolved, which is what forces the spectral route to double.

#include <Eigen/Core>

#include "cca/centered_products.h"
#include "cca/low_rank_rows.h"

namespace cca {

// How the m×m Gram of wide float data is summed.
enum class GramPrecision {
  // Products summed in double (cca/centered_products.h): the spectral route's.
  kDouble,
  // Products summed in float over short column blocks, the blocks in double
  // (cca/row_gram.h): about 1e-6 relative per entry, far inside what the
  // conditioning above needs, at twice or more the speed.
  kFloatBlocks,
};

struct RidgeSolution {
  Eigen::MatrixXd G;      // n × p
  double sigma_max = 0;   // of A1; 0 when A1 = 0, and then G = 0
};

// `a2` is A2 as it enters the fit (centred by the caller when wanted); `ridge`
// > 0. kFloatBlocks applies to wide float data only (others sum in double).
// Throws std::invalid_argument on ridge ≤ 0 or mismatched sizes and
// std::runtime_error when the factorization fails (non-finite data).
template <typename Scalar>
RidgeSolution ridge_cholesky(const DataMatrix<Scalar>& x,
                             const Eigen::RowVectorXd& mean,
                             const Eigen::MatrixXd& a2, double ridge,
                             GramPrecision precision = GramPrecision::kDouble);

// The same fit for `x` (m×n) stacked over `more`'s k rows (cca/low_rank_rows.h),
// `a2` (m + k)×p and `mean` those of the stacked rows: the Gram's states
// block in float blocks, everything that touches `more` from its basis in
// double. Wide problems only (m + k ≤ n); throws std::invalid_argument
// otherwise, as above.
RidgeSolution ridge_cholesky(const Eigen::MatrixXf& x, const LowRankRows& more,
                             const Eigen::RowVectorXd& mean,
                             const Eigen::MatrixXd& a2, double ridge);

}  // namespace cca
