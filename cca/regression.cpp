#include "cca/regression.h"

#include <Eigen/SVD>
#include <algorithm>
#include <sstream>

#include "cca/centered_products.h"
#include "cca/check_data.h"
#include "cca/ridge.h"
#include "cca/spectrum.h"

namespace cca {
namespace {

template <typename Scalar>
RegressionModel Fit(const DataMatrix<Scalar>& inputs,
                    const Eigen::MatrixXd& outputs,
                    const RegressionOptions& options) {
  options.Check();
  check_paired_data("fit_regression", inputs, outputs);
  const Eigen::Index n = inputs.cols();
  const Eigen::Index p = outputs.cols();
  const double tolerance = options.relative_tolerance;

  Eigen::RowVectorXd mean1 = Eigen::RowVectorXd::Zero(n);
  Eigen::RowVectorXd mean2 = Eigen::RowVectorXd::Zero(p);
  if (options.center) {
    mean1 = column_means(inputs);
    mean2 = outputs.colwise().mean();
  }
  RegressionModel model;
  model.G = Eigen::MatrixXf::Zero(n, p);
  model.input_mean = mean1.cast<float>();
  model.output_mean = mean2.cast<float>();

  // A2 = U2 D2 V2ᵀ is m×p with p small: cheap whichever way.
  const ThinSvd s2 = thin_svd(outputs.rowwise() - mean2, tolerance);
  model.output_rank = static_cast<int>(s2.sigma.size());
  if (options.ResolvedSolver(inputs.rows(), n) ==
      RegressionSolver::kRidgeCholesky) {
    const RidgeSolution ridge =
        ridge_cholesky(inputs, mean1, outputs.rowwise() - mean2, options.ridge,
                       GramPrecision::kFloatBlocks);
    model.G = ridge.G.cast<float>();
    model.rank = ridge.sigma_max > 0.0
                     ? static_cast<int>(std::min(inputs.rows(), n))
                     : 0;
    model.input_rank = -1;  // not computed: no decomposition of A1
    return model;
  }
  // A1 = U1 D1 V1ᵀ through the Gram of its short side: `wide` keeps U1 (m×r),
  // otherwise V1 (n×r); the other factor stays implicit, A1·V1·D1⁻¹ or
  // A1ᵀ·U1·D1⁻¹, and is only ever applied to thin matrices.
  const bool wide = inputs.rows() <= n;
  const GramSpectrum s1 = spectrum_from_gram(
      wide ? centered_row_gram(inputs, mean1)
           : centered_column_gram(inputs, mean1),
      tolerance);
  const Eigen::Index rank =
      truncated_rank(s1.sigma, options.energy_kept, options.max_rank);
  model.rank = static_cast<int>(rank);
  model.input_rank = static_cast<int>(s1.sigma.size());
  if (rank == 0 || model.output_rank == 0) return model;

  const Eigen::VectorXd sigma = s1.sigma.head(rank);
  const Eigen::MatrixXd vectors = s1.vectors.leftCols(rank);

  // U1ᵀU2 (rank × r2) = U diag(ρ) Vᵀ.
  const Eigen::MatrixXd u1t_u2 =
      wide ? Eigen::MatrixXd(vectors.transpose() * s2.U)
           : Eigen::MatrixXd(
                 sigma.cwiseInverse().asDiagonal() *
                 (vectors.transpose() *
                  centered_transpose_times(inputs, mean1, s2.U)));
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(
      u1t_u2, Eigen::ComputeThinU | Eigen::ComputeThinV);
  model.correlations = svd.singularValues().cwiseMin(1.0);

  // G = V1·diag(f(σ))·X with X = U [diag(ρ)] Vᵀ D2 V2ᵀ (rank × p).
  const Eigen::MatrixXd d2_v2t = s2.sigma.asDiagonal() * s2.V.transpose();
  const Eigen::MatrixXd x =
      options.weight_by_correlation
          ? Eigen::MatrixXd(u1t_u2 * d2_v2t)
          : Eigen::MatrixXd(svd.matrixU() *
                            (svd.matrixV().transpose() * d2_v2t));
  // f(σ) = 1/σ, or σ/(σ² + λσ_max²) with ridge.
  const double damping = options.ridge * sigma(0) * sigma(0);
  const Eigen::ArrayXd f = sigma.array() / (sigma.array().square() + damping);

  if (wide) {
    // V1 = A1ᵀ·U1·D1⁻¹, so G = A1ᵀ·(U1·diag(f/σ)·X).
    const Eigen::MatrixXd y =
        vectors * ((f / sigma.array()).matrix().asDiagonal() * x);
    const Eigen::MatrixXd g = centered_transpose_times(inputs, mean1, y);
    model.G = g.cast<float>();
  } else {
    model.G = (vectors * (f.matrix().asDiagonal() * x)).cast<float>();
  }
  return model;
}

}  // namespace

RegressionModel fit_regression(const Eigen::MatrixXd& inputs,
                               const Eigen::MatrixXd& outputs,
                               const RegressionOptions& options) {
  return Fit(inputs, outputs, options);
}

RegressionModel fit_regression(const Eigen::MatrixXf& inputs,
                               const Eigen::MatrixXd& outputs,
                               const LowRankRows& more,
                               const RegressionOptions& options) {
  const Eigen::Index m = inputs.rows(), k = more.rows(), n = inputs.cols();
  if (more.basis.rows() != more.coefficients.cols() ||
      (k > 0 && more.basis.cols() != n) || more.targets.rows() != k ||
      (k > 0 && more.targets.cols() != outputs.cols())) {
    std::ostringstream problem;
    problem << "fit_regression: the factored rows disagree (coefficients "
            << more.coefficients.rows() << "x" << more.coefficients.cols()
            << ", basis " << more.basis.rows() << "x" << more.basis.cols()
            << ", targets " << more.targets.rows() << "x" << more.targets.cols()
            << ", data " << m << "x" << n << ", outputs " << outputs.rows()
            << "x" << outputs.cols() << ")";
    throw std::invalid_argument(problem.str());
  }
  if (k == 0) return Fit(inputs, outputs, options);
  options.Check();
  const bool factored = m + k <= n &&
                        options.ResolvedSolver(m + k, n) ==
                            RegressionSolver::kRidgeCholesky;
  if (!factored) {
    Eigen::MatrixXf stacked(m + k, n);
    stacked << inputs, more.materialized();
    Eigen::MatrixXd targets(m + k, outputs.cols());
    targets << outputs, more.targets;
    return Fit(stacked, targets, options);
  }
  check_paired_data("fit_regression", inputs, outputs);
  if (!all_finite(more.coefficients) || !all_finite(more.basis) ||
      !all_finite(more.targets)) {
    throw std::invalid_argument(
        "fit_regression: the factored rows contain NaN or infinity");
  }
  const auto total = static_cast<double>(m + k);
  Eigen::RowVectorXd mean1 = Eigen::RowVectorXd::Zero(n);
  Eigen::RowVectorXd mean2 = Eigen::RowVectorXd::Zero(outputs.cols());
  if (options.center) {
    mean1 = (static_cast<double>(m) * column_means(inputs) +
             more.coefficients.colwise().sum() * more.basis.cast<double>()) /
            total;
    mean2 = (outputs.colwise().sum() + more.targets.colwise().sum()) / total;
  }
  Eigen::MatrixXd a2(m + k, outputs.cols());
  a2 << outputs, more.targets;
  a2.rowwise() -= mean2;
  const RidgeSolution ridge =
      ridge_cholesky(inputs, more, mean1, a2, options.ridge);
  RegressionModel model;
  model.G = ridge.G.cast<float>();
  model.input_mean = mean1.cast<float>();
  model.output_mean = mean2.cast<float>();
  model.output_rank = static_cast<int>(thin_svd(a2, options.relative_tolerance).sigma.size());
  model.rank = ridge.sigma_max > 0.0 ? static_cast<int>(m + k) : 0;
  model.input_rank = -1;  // not computed: no decomposition of A1
  return model;
}

RegressionModel fit_regression(const Eigen::MatrixXf& inputs,
                               const Eigen::MatrixXd& outputs,
                               const RegressionOptions& options) {
  return Fit(inputs, outputs, options);
}

}  // namespace cca
