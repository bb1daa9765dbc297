#pragma once

// The tracker's regression matrix G (paper eq. 8): Δb ≈ r·G for a row residual
// r (length n) and a row state change Δb (length p).
//
// From CCA (cca/correlation.h), Δb·W2 = r·W1 and W2⁻¹ = Vᵀ D2 V2ᵀ give
//   G = V1 D1⁻¹ U Vᵀ D2 V2ᵀ             (weight_by_correlation = false)
//   G = V1 D1⁻¹ U diag(ρ) Vᵀ D2 V2ᵀ     (true; = V1 D1⁻¹ U1ᵀ A2).
// The paper prints the first Vᵀ as V2ᵀ, which does not conform: a typo.
// In the tracker n (pixels) ≫ m (training states), so every ρ is 1 and both
// are the minimum-norm least-squares fit A1⁺·A2, which interpolates the
// training set. How it generalizes is set by how A1's spectrum is cut
// (relative_tolerance, energy_kept, max_rank) or damped (ridge); check it with
// relative_prediction_error on held-out samples.
//
// Solvers (RegressionOptions::solver):
// - kSpectral, Weenink's route: one m×m Gram of A1 in double, built over
//   column blocks (cca/spectrum.h says why that is accurate enough), its
//   eigendecomposition, and G = A1ᵀ·Y for an m×p matrix Y; no n×n matrix is
//   formed. When m > n the n×n Gram is used.
// - kRidgeCholesky, with ridge > 0 and no cuts: G = A1ᵀ·(A1·A1ᵀ + λI)⁻¹·A2,
//   λ = ridge·σ_max², from one Cholesky factorization and a few Lanczos
//   steps for σ_max (cca/ridge.h); for float data the Gram's products are
//   summed in float over short blocks. It is kSpectral's G with
//   weight_by_correlation, and kSpectral's G without it whenever every ρ = 1
//   (the tracker: n ≫ m), to within the float rounding of the Gram
//   (tests/cca/ridge_test.cpp bounds the difference); kAuto picks it there.

#include <Eigen/Core>

#include "cca/low_rank_rows.h"
#include "cca/options.h"

namespace cca {

struct RegressionModel {
  Eigen::MatrixXf G;               // n × p, float like the tracker's residuals
  Eigen::RowVectorXf input_mean;   // n; r̄ removed before r·G (0 if uncentred)
  Eigen::RowVectorXf output_mean;  // p; Δb̄ added after (0 if uncentred)
  int rank = 0;         // singular directions of A1 used, after truncation
                        // (kRidgeCholesky: min(m, n), all of them damped; 0 if A1 = 0)
  int input_rank = 0;   // numerical rank of A1, before energy/max_rank cuts
                        // (kRidgeCholesky: -1, not computed)
  int output_rank = 0;  // numerical rank of A2
  // Canonical correlations between the kept A1 subspace and A2, descending.
  // All ≈ 1 when the kept subspace contains A2's columns (n ≥ m, no cuts).
  // Empty with kRidgeCholesky, which does not compute them.
  Eigen::VectorXd correlations;

  // (r − input_mean)·G + output_mean; throws std::invalid_argument on a
  // residual whose length is not n.
  Eigen::RowVectorXf predict(const Eigen::RowVectorXf& residual) const;
  // predict() applied to every row of an k×n matrix.
  Eigen::MatrixXf predict_rows(const Eigen::MatrixXf& residuals) const;
  // output_mean − input_mean·G, so that predict(r) = r·G + bias().
  Eigen::RowVectorXf bias() const;
};

// inputs: m×n residuals, outputs: m×p state changes, one sample per row.
// Throws std::invalid_argument on bad options, mismatched or empty data, or
// non-finite entries. The float overload never copies `inputs` whole to
// double (blocks of 256 columns are converted as needed). Pass concrete
// matrices: an Eigen expression is ambiguous between the two overloads.
RegressionModel fit_regression(const Eigen::MatrixXd& inputs,
                               const Eigen::MatrixXd& outputs,
                               const RegressionOptions& options = {});
RegressionModel fit_regression(const Eigen::MatrixXf& inputs,
                               const Eigen::MatrixXd& outputs,
                               const RegressionOptions& options = {});

// `inputs` and `outputs` stacked over `more`'s rows and targets: the model the
// stacked matrices give (to within the float rounding of the ridge Gram).
// kRidgeCholesky on a wide problem forms `more`'s share of the Gram and of G
// from its basis (cca/ridge.h); other solvers and shapes fit the rows
// materialized. Throws as above, and on a `more` whose sizes disagree.
RegressionModel fit_regression(const Eigen::MatrixXf& inputs,
                               const Eigen::MatrixXd& outputs,
                               const LowRankRows& more,
                               const RegressionOptions& options = {});

// ‖predict_rows(inputs) − outputs‖_F / ‖outputs‖_F, e.g. on held-out samples;
// 0 or +inf when outputs are all zero (prediction exact or not).
double relative_prediction_error(const RegressionModel& model,
                                 const Eigen::MatrixXd& inputs,
                                 const Eigen::MatrixXd& outputs);
double relative_prediction_error(const RegressionModel& model,
                                 const Eigen::MatrixXf& inputs,
                                 const Eigen::MatrixXd& outputs);

}  // namespace cca
