#pragma once

// Options for cca/correlation.h and cca/regression.h.
//
// Tolerances are relative to the largest singular value σ_max of the centred
// (or uncentred) data matrix. Every SVD in cca/ goes through a Gram matrix
// (see cca/spectrum.h), which resolves singular values only down to about
// 1e-7·σ_max; a smaller relative_tolerance is raised to kGramToleranceFloor.

#include <cstddef>

namespace cca {

// Smallest relative singular value the Gram route can tell from rounding
// noise: ≈ √(c·ε) with ε = 2.2e-16 and c a modest multiple of the dimension.
inline constexpr double kGramToleranceFloor = 1.5e-7;

struct CorrelationOptions {
  // CCA is defined on centred data; false only when the rows are already
  // deviations from a reference the caller wants kept.
  bool center = true;
  // σ < relative_tolerance·σ_max counts as zero when ranks are decided. 1e-6 is
  // a decade above kGramToleranceFloor and below float data's own noise.
  double relative_tolerance = 1e-6;

  // Throws std::invalid_argument naming the offending field.
  void Check() const;
};

// How fit_regression solves for G (cca/regression.h has the formulas).
enum class RegressionSolver {
  // kRidgeCholesky where it gives kSpectral's G: ridge > 0, no energy_kept or
  // max_rank cut, and weight_by_correlation or at most as many rows as
  // columns (wide A1 of full row rank has every ρ = 1, where both spectral
  // forms are the ridge fit). Else kSpectral. Wide but rank-deficient data
  // whose A2 leaves A1's row space have some ρ < 1, where the unweighted
  // spectral G differs: ask for kSpectral to get that one.
  kAuto,
  // Weenink's CCA (paper eq. 6 and 8) through the eigendecomposition of A1's
  // Gram: the reference, and the only solver for cuts and ridge = 0.
  kSpectral,
  // The ridge fit from one Cholesky factorization of the Gram plus λI, with
  // σ_max from a few Lanczos steps: no eigendecomposition. Needs ridge > 0,
  // energy_kept = 1 and max_rank = 0.
  kRidgeCholesky,
};

// "auto", "spectral", "ridge-cholesky"; parse_regression_solver throws
// std::invalid_argument naming the accepted names.
const char* regression_solver_name(RegressionSolver solver);
RegressionSolver parse_regression_solver(const char* name);

struct RegressionOptions {
  // The tracker's residuals and state changes are both relative to a
  // reference, so an uncentred fit maps r = 0 to Δb = 0. When true the means
  // are stored and predict() returns (r − r̄)·G + Δb̄.
  bool center = false;
  // As CorrelationOptions::relative_tolerance, for A1 and A2 separately; on A2
  // it is relative to A2's own σ_max, so keep Δb's columns comparably scaled.
  double relative_tolerance = 1e-6;
  // Keep the leading singular values of A1 holding this fraction of Σσ²; with
  // n ≫ m the trailing ones fit noise (1 keeps all, as the paper does).
  double energy_kept = 1.0;
  // Upper bound on the number of singular directions of A1 used (0 = none).
  int max_rank = 0;
  // Tikhonov λ relative to σ_max²: 1/σ becomes σ/(σ² + ridge·σ_max²). Damps
  // rather than cuts the small directions (0 = the paper's plain inverse).
  double ridge = 0.0;
  // false: the paper's eq. 8, which takes every ρ ≈ 1, G = V1 D1⁻¹ U Vᵀ D2 V2ᵀ.
  // true: G = V1 D1⁻¹ U diag(ρ) Vᵀ D2 V2ᵀ = V1 D1⁻¹ U1ᵀ A2, the least-squares
  // fit on the kept subspace. Identical when all ρ = 1 (A1 of full row rank,
  // no cuts); once A1 is cut some ρ < 1 and false inflates those directions.
  bool weight_by_correlation = false;
  // kAuto takes the fast ridge solver wherever it gives the same G.
  RegressionSolver solver = RegressionSolver::kAuto;

  // Throws std::invalid_argument naming the offending field, or the solver
  // with options it cannot honour.
  void Check() const;
  // The solver fit_regression runs for inputs of `rows` × `cols`: `solver`,
  // or kAuto resolved as described there.
  RegressionSolver ResolvedSolver(std::ptrdiff_t rows, std::ptrdiff_t cols) const;
};

}  // namespace cca
