// The ridge-Cholesky solver (cca/ridge.h, RegressionSolver::kRidgeCholesky)
// against an independent closed form: argmin ‖A1·G − A2‖² + λ‖G‖² solved as
// the least-squares problem [A1; √λ·I]·G = [A2; 0] by column-pivoting QR,
// with λ = ridge·σ_max² and σ_max from BDCSVD. Also against the spectral
// solver it replaces, on zero rows, degenerate data and held-out samples.

#include <gtest/gtest.h>

#include <cmath>

#include "cca/regression.h"
#include "cca/ridge.h"
#include "random_data.h"

namespace {

using cca_test::Gaussian;
using cca_test::Orthonormal;

// A1 (rows × cols) with singular values falling from 10 to 1e-4, like the
// tracker's residuals, so that the ridge matters.
Eigen::MatrixXd Decaying(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng) {
  const Eigen::Index k = std::min(rows, cols);
  Eigen::VectorXd sigma(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    sigma(i) = 10.0 * std::pow(1e-5, static_cast<double>(i) / static_cast<double>(k - 1));
  }
  return Orthonormal(rows, k, rng) * sigma.asDiagonal() * Orthonormal(cols, k, rng).transpose();
}

Eigen::MatrixXd ClosedFormRidge(const Eigen::MatrixXd& a1, const Eigen::MatrixXd& a2,
                                double ridge) {
  const double sigma_max = cca_test::SingularValues(a1)(0);
  const double root_lambda = std::sqrt(ridge) * sigma_max;
  const Eigen::Index m = a1.rows(), n = a1.cols();
  Eigen::MatrixXd stacked(m + n, n);
  stacked << a1, root_lambda * Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd target = Eigen::MatrixXd::Zero(m + n, a2.cols());
  target.topRows(m) = a2;
  return cca_test::LeastSquares(stacked, target);
}

cca::RegressionOptions Ridge(double ridge, cca::RegressionSolver solver, bool center = false) {
  cca::RegressionOptions options;
  options.ridge = ridge;
  options.solver = solver;
  options.center = center;
  return options;
}

constexpr auto kCholesky = cca::RegressionSolver::kRidgeCholesky;
constexpr auto kSpectral = cca::RegressionSolver::kSpectral;

// Float-block Gram entries are good to ~1e-6 relative and the ridge's
// condition number is up to 1 + 1/ridge: a few 1e-5 on these deliberately
// ill-conditioned problems (measured 1.6e-5), ~1e-6 on the tracker's.
constexpr double kFloatGramTolerance = 5e-5;

double RelativeDifference(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  return (got - want).norm() / want.norm();
}

TEST(RidgeCholesky, MatchesTheClosedFormWideAndTall) {
  std::mt19937 rng(23);
  for (const auto& [m, n] : {std::pair<Eigen::Index, Eigen::Index>{60, 300}, {300, 40}, {50, 50}}) {
    for (const double ridge : {1e-3, 1e-1}) {
      SCOPED_TRACE(testing::Message() << m << "x" << n << " ridge " << ridge);
      const Eigen::MatrixXd a1 = Decaying(m, n, rng);
      const Eigen::MatrixXd a2 = Gaussian(m, 5, rng);
      const cca::RegressionModel model =
          cca::fit_regression(a1, a2, Ridge(ridge, kCholesky));
      // G is stored in float.
      EXPECT_LT(RelativeDifference(model.G.cast<double>(), ClosedFormRidge(a1, a2, ridge)), 1e-6);
      EXPECT_EQ(model.rank, std::min(m, n));
      EXPECT_EQ(model.input_rank, -1);
      EXPECT_EQ(model.output_rank, 5);
      EXPECT_EQ(model.correlations.size(), 0);
    }
  }
}

TEST(RidgeCholesky, CentredFitIsTheClosedFormOnCentredData) {
  std::mt19937 rng(29);
  const Eigen::MatrixXd x = (Decaying(80, 250, rng).array() + 3.0).matrix();
  const Eigen::MatrixXd y = (Gaussian(80, 4, rng).array() - 1.0).matrix();
  const cca::RegressionModel model = cca::fit_regression(x, y, Ridge(1e-3, kCholesky, true));
  const Eigen::MatrixXd a1 = x.rowwise() - x.colwise().mean();
  const Eigen::MatrixXd a2 = y.rowwise() - y.colwise().mean();
  EXPECT_LT(RelativeDifference(model.G.cast<double>(), ClosedFormRidge(a1, a2, 1e-3)), 1e-6);
  EXPECT_TRUE(model.input_mean.cast<double>().isApprox(x.colwise().mean(), 1e-6));
}

TEST(RidgeCholesky, FloatDataWithTheFloatBlockGram) {
  // The tracker's case: float residuals, m < n, products summed in float
  // over 128-column blocks. Agreement with the double closed form is set by
  // float rounding, not by the solver.
  std::mt19937 rng(31);
  const Eigen::MatrixXf x = Decaying(150, 700, rng).cast<float>();
  const Eigen::MatrixXd y = Gaussian(150, 6, rng);
  const Eigen::MatrixXd want = ClosedFormRidge(x.cast<double>(), y, 1e-3);
  const cca::RegressionModel model = cca::fit_regression(x, y, Ridge(1e-3, kCholesky));
  EXPECT_LT(RelativeDifference(model.G.cast<double>(), want), kFloatGramTolerance);
  // The same Gram through the double products, for comparison.
  const cca::RidgeSolution in_double = cca::ridge_cholesky(
      x, Eigen::RowVectorXd::Zero(700), y, 1e-3, cca::GramPrecision::kDouble);
  EXPECT_LT(RelativeDifference(in_double.G, want), 1e-6);
}

TEST(RidgeCholesky, EqualsTheSpectralSolverItReplaces) {
  std::mt19937 rng(37);
  // Wide of full row rank: every ρ = 1, so both spectral forms agree with it.
  const Eigen::MatrixXf wide = Decaying(120, 900, rng).cast<float>();
  const Eigen::MatrixXd wide_out = Gaussian(120, 6, rng);
  const cca::RegressionModel fast = cca::fit_regression(wide, wide_out, Ridge(1e-3, kCholesky));
  for (const bool weighted : {false, true}) {
    cca::RegressionOptions spectral = Ridge(1e-3, kSpectral);
    spectral.weight_by_correlation = weighted;
    const cca::RegressionModel exact = cca::fit_regression(wide, wide_out, spectral);
    EXPECT_LT(RelativeDifference(fast.G.cast<double>(), exact.G.cast<double>()),
              kFloatGramTolerance)
        << "weighted " << weighted;
  }
  // Tall: equal to the weighted spectral G.
  const Eigen::MatrixXd tall = Decaying(400, 30, rng);
  const Eigen::MatrixXd tall_out = Gaussian(400, 3, rng);
  cca::RegressionOptions weighted = Ridge(1e-2, kSpectral, true);
  weighted.weight_by_correlation = true;
  cca::RegressionOptions cholesky = weighted;
  cholesky.solver = kCholesky;
  EXPECT_LT(RelativeDifference(cca::fit_regression(tall, tall_out, cholesky).G.cast<double>(),
                               cca::fit_regression(tall, tall_out, weighted).G.cast<double>()),
            1e-6);
}

TEST(RidgeCholesky, ZeroRowsOfTheInputsChangeNothing) {
  // A zero residual row adds a constant to the objective whatever its target:
  // G is that of the other rows (the mouth SFI under eye states, say).
  std::mt19937 rng(41);
  const Eigen::MatrixXd a1 = Decaying(70, 260, rng);
  const Eigen::MatrixXd a2 = Gaussian(70, 4, rng);
  Eigen::MatrixXd padded_in = Eigen::MatrixXd::Zero(90, 260);
  Eigen::MatrixXd padded_out = Gaussian(90, 4, rng);
  for (Eigen::Index i = 0; i < 70; ++i) {  // zero rows interleaved
    padded_in.row(i + i / 4) = a1.row(i);
    padded_out.row(i + i / 4) = a2.row(i);
  }
  const cca::RegressionModel from_double =
      cca::fit_regression(padded_in, padded_out, Ridge(1e-3, kCholesky));
  EXPECT_LT(RelativeDifference(from_double.G.cast<double>(), ClosedFormRidge(a1, a2, 1e-3)), 1e-6);
  // Float data: against the closed form of the same rounded rows, within
  // the float-block Gram's rounding times the condition number (≤ 1001).
  const cca::RegressionModel from_float = cca::fit_regression(
      Eigen::MatrixXf(padded_in.cast<float>()), padded_out, Ridge(1e-3, kCholesky));
  const Eigen::MatrixXd rounded = a1.cast<float>().cast<double>();
  EXPECT_LT(RelativeDifference(from_float.G.cast<double>(), ClosedFormRidge(rounded, a2, 1e-3)), kFloatGramTolerance);
}

TEST(RidgeCholesky, ZeroDataGiveAZeroMap) {
  const Eigen::MatrixXd zeros = Eigen::MatrixXd::Zero(20, 50);
  std::mt19937 rng(43);
  const Eigen::MatrixXd outputs = Gaussian(20, 3, rng);
  const cca::RegressionModel no_input = cca::fit_regression(zeros, outputs, Ridge(1e-3, kCholesky));
  EXPECT_EQ(no_input.rank, 0);
  EXPECT_TRUE(no_input.G.isZero(0.0f));
  const cca::RegressionModel no_output = cca::fit_regression(
      Gaussian(20, 50, rng), Eigen::MatrixXd::Zero(20, 3), Ridge(1e-3, kCholesky));
  EXPECT_EQ(no_output.output_rank, 0);
  EXPECT_TRUE(no_output.G.isZero(0.0f));
}

TEST(RidgeCholesky, HeldOutErrorIsTheSpectralSolvers) {
  // Latent factors drive inputs and outputs, plus nuisance and noise (as in
  // regularization_test): the fast solver must generalize exactly as well.
  std::mt19937 rng(47);
  const Eigen::Index n = 1500, factors = 6;
  const Eigen::MatrixXd patterns = Gaussian(factors, n, rng);
  const Eigen::MatrixXd effects = Gaussian(factors, 4, rng);
  auto sample = [&](Eigen::Index m, Eigen::MatrixXf& inputs, Eigen::MatrixXd& outputs) {
    const Eigen::MatrixXd latent = Gaussian(m, factors, rng);
    inputs = (latent * patterns + 0.3 * Gaussian(m, n, rng)).cast<float>();
    outputs = latent * effects + 0.2 * Gaussian(m, 4, rng);
  };
  Eigen::MatrixXf train_in, test_in;
  Eigen::MatrixXd train_out, test_out;
  sample(250, train_in, train_out);
  sample(500, test_in, test_out);
  const double fast = cca::relative_prediction_error(
      cca::fit_regression(train_in, train_out, Ridge(1e-2, kCholesky)), test_in, test_out);
  const double exact = cca::relative_prediction_error(
      cca::fit_regression(train_in, train_out, Ridge(1e-2, kSpectral)), test_in, test_out);
  EXPECT_LE(fast, exact * (1 + 1e-5));
  EXPECT_GE(fast, exact * (1 - 1e-5));
}

TEST(RidgeCholesky, RejectsBadArguments) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Ones(5, 8);
  const Eigen::MatrixXd y = Eigen::MatrixXd::Ones(5, 2);
  const Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(8);
  EXPECT_THROW(cca::ridge_cholesky(x, mean, y, 0.0), std::invalid_argument);
  EXPECT_THROW(cca::ridge_cholesky(x, Eigen::RowVectorXd::Zero(7), y, 1e-3), std::invalid_argument);
  EXPECT_THROW(cca::ridge_cholesky(x, mean, Eigen::MatrixXd::Ones(4, 2), 1e-3),
               std::invalid_argument);
}

// Rows given as coefficients·basis (cca/low_rank_rows.h), like the tracker's
// brightness rows: the factored fit against the closed form on the stacked
// rows, centred or not (uncentred, a zero state row is left out of the Gram,
// as the tracker's mouth and eye SFIs have them); and the solver that takes
// the rows materialized.
TEST(RidgeCholesky, FactoredRowsGiveTheStackedRowsFit) {
  std::mt19937 rng(31);
  const Eigen::Index m = 60, k = 90, r = 3, n = 400, p = 4;
  Eigen::MatrixXd states = Decaying(m, n, rng);
  states.row(7).setZero();
  cca::LowRankRows more;
  more.coefficients = Gaussian(k, r, rng);
  more.basis = (0.3 * Gaussian(r, n, rng)).cast<float>();
  more.targets = 0.1 * Gaussian(k, p, rng);
  const Eigen::MatrixXf inputs = states.cast<float>();
  const Eigen::MatrixXd outputs = Gaussian(m, p, rng);
  Eigen::MatrixXd stacked(m + k, n), targets(m + k, p);
  stacked << inputs.cast<double>(), more.coefficients * more.basis.cast<double>();
  targets << outputs, more.targets;
  for (const auto& [ridge, center] : {std::pair{1e-3, true}, {1e-1, true}, {1e-3, false}}) {
    SCOPED_TRACE(testing::Message() << "ridge " << ridge << (center ? ", centred" : ", uncentred"));
    const Eigen::RowVectorXd mean1 = center ? Eigen::RowVectorXd(stacked.colwise().mean())
                                            : Eigen::RowVectorXd::Zero(n);
    const Eigen::RowVectorXd mean2 = center ? Eigen::RowVectorXd(targets.colwise().mean())
                                            : Eigen::RowVectorXd::Zero(p);
    const cca::RegressionModel factored =
        cca::fit_regression(inputs, outputs, more, Ridge(ridge, kCholesky, center));
    const Eigen::MatrixXd want = ClosedFormRidge(stacked.rowwise() - mean1, targets.rowwise() - mean2, ridge);
    EXPECT_LT(RelativeDifference(factored.G.cast<double>(), want), kFloatGramTolerance);
    EXPECT_LT((factored.input_mean.cast<double>() - mean1).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((factored.output_mean.cast<double>() - mean2).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_EQ(factored.rank, m + k);
    EXPECT_EQ(factored.output_rank, p);
    // The spectral solver fits the rows materialized, as the stacked matrices would.
    const cca::RegressionModel spectral =
        cca::fit_regression(inputs, outputs, more, Ridge(ridge, kSpectral, center));
    const cca::RegressionModel spectral_stacked = cca::fit_regression(
        Eigen::MatrixXf(stacked.cast<float>()), targets, Ridge(ridge, kSpectral, center));
    EXPECT_LT(RelativeDifference(spectral.G.cast<double>(), spectral_stacked.G.cast<double>()), 1e-6);
  }
  cca::LowRankRows bad = more;
  bad.targets = Eigen::MatrixXd::Zero(k - 1, p);
  EXPECT_THROW(cca::fit_regression(inputs, outputs, bad, Ridge(1e-3, kCholesky, true)), std::invalid_argument);
  bad = more;
  bad.basis = Eigen::MatrixXf::Zero(r, n - 1);
  EXPECT_THROW(cca::fit_regression(inputs, outputs, bad, Ridge(1e-3, kCholesky, true)), std::invalid_argument);
  bad = more;
  bad.coefficients(0, 0) = NAN;
  EXPECT_THROW(cca::fit_regression(inputs, outputs, bad, Ridge(1e-3, kCholesky, true)), std::invalid_argument);
}

}  // namespace
