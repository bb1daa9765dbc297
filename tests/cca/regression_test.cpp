// fit_regression against independent least-squares answers: the exact map,
// CompleteOrthogonalDecomposition's minimum-norm solution, and ordinary least
// squares; plus centring, rank deficiency and the prediction API.

#include "cca/regression.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "random_data.h"

namespace {

using cca_test::Gaussian;

// A1⁺·A2: the minimum-norm least-squares solution, computed independently.
Eigen::MatrixXd MinimumNorm(const Eigen::MatrixXd& a1,
                            const Eigen::MatrixXd& a2) {
  return cca_test::MinimumNormSolve(a1, a2);
}

cca::RegressionOptions Options(bool center, bool weighted) {
  cca::RegressionOptions options;
  options.center = center;
  options.weight_by_correlation = weighted;
  return options;
}

// G is stored in float, so agreement is to ~1e-6 relative, not 1e-12.
constexpr double kFloatTolerance = 1e-5;

TEST(FitRegression, RecoversExactMapWhenTall) {
  std::mt19937 rng(31);
  const Eigen::MatrixXd inputs = Gaussian(500, 20, rng);
  const Eigen::MatrixXd map = Gaussian(20, 6, rng);
  const Eigen::MatrixXd outputs = inputs * map;
  for (const bool center : {false, true}) {
    for (const bool weighted : {false, true}) {
      SCOPED_TRACE(testing::Message() << "center " << center << " weighted "
                                      << weighted);
      const cca::RegressionModel model =
          cca::fit_regression(inputs, outputs, Options(center, weighted));
      EXPECT_EQ(model.rank, 20);
      EXPECT_EQ(model.output_rank, 6);
      EXPECT_TRUE(model.G.cast<double>().isApprox(map, kFloatTolerance));
      EXPECT_LT(cca::relative_prediction_error(model, inputs, outputs),
                kFloatTolerance);
    }
  }
  // The float path for tall data (row-block Gram) solves the same problem.
  const Eigen::MatrixXf inputs_f = inputs.cast<float>();
  const cca::RegressionModel from_float =
      cca::fit_regression(inputs_f, outputs, Options(true, true));
  EXPECT_TRUE(from_float.G.cast<double>().isApprox(
      MinimumNorm(inputs_f.cast<double>(), outputs), kFloatTolerance));
}

// m < n: every ρ is 1, both forms of G are A1⁺·A2, and they interpolate.
TEST(FitRegression, WideIsMinimumNormLeastSquares) {
  std::mt19937 rng(32);
  const Eigen::MatrixXd inputs = Gaussian(60, 400, rng);
  const Eigen::MatrixXd outputs = Gaussian(60, 5, rng);
  const Eigen::MatrixXd reference = MinimumNorm(inputs, outputs);
  for (const bool weighted : {false, true}) {
    const cca::RegressionModel model =
        cca::fit_regression(inputs, outputs, Options(false, weighted));
    EXPECT_EQ(model.rank, 60);
    EXPECT_TRUE(model.correlations.isApprox(Eigen::VectorXd::Ones(5), 1e-10));
    EXPECT_TRUE(model.G.cast<double>().isApprox(reference, kFloatTolerance));
    EXPECT_LT(cca::relative_prediction_error(model, inputs, outputs),
              kFloatTolerance);
  }
  // The float path (blocked conversion) gives the same G.
  const Eigen::MatrixXf inputs_f = inputs.cast<float>();
  const cca::RegressionModel from_float = cca::fit_regression(inputs_f, outputs);
  EXPECT_TRUE(from_float.G.cast<double>().isApprox(
      MinimumNorm(inputs_f.cast<double>(), outputs), kFloatTolerance));
  EXPECT_LT(cca::relative_prediction_error(from_float, inputs_f, outputs),
            1e-4);
}

// With noise and m > n, the correlation-weighted G is ordinary least squares;
// the paper's unweighted form is not (it takes ρ = 1 where ρ < 1).
TEST(FitRegression, WeightedTallIsOrdinaryLeastSquares) {
  std::mt19937 rng(33);
  const Eigen::MatrixXd inputs = Gaussian(400, 12, rng);
  const Eigen::MatrixXd outputs =
      inputs * Gaussian(12, 4, rng) + 2.0 * Gaussian(400, 4, rng);
  const Eigen::MatrixXd reference = MinimumNorm(inputs, outputs);
  const cca::RegressionModel weighted =
      cca::fit_regression(inputs, outputs, Options(false, true));
  EXPECT_TRUE(weighted.G.cast<double>().isApprox(reference, kFloatTolerance));
  EXPECT_LT(weighted.correlations.maxCoeff(), 0.9999);
  const cca::RegressionModel paper =
      cca::fit_regression(inputs, outputs, Options(false, false));
  EXPECT_FALSE(paper.G.cast<double>().isApprox(reference, 1e-2));
}

TEST(FitRegression, CenteredFitHandlesOffsets) {
  std::mt19937 rng(34);
  const Eigen::RowVectorXd offset1 = 10.0 * Gaussian(1, 15, rng);
  const Eigen::RowVectorXd offset2 = 5.0 * Gaussian(1, 3, rng);
  const Eigen::MatrixXd map = Gaussian(15, 3, rng);
  const Eigen::MatrixXd base = Gaussian(300, 15, rng);
  const Eigen::MatrixXd inputs = base.rowwise() + offset1;
  const Eigen::MatrixXd outputs = (base * map).rowwise() + offset2;

  // Affine data: a centred fit is exact, an uncentred one cannot be.
  const cca::RegressionModel centred =
      cca::fit_regression(inputs, outputs, Options(true, false));
  EXPECT_TRUE(centred.G.cast<double>().isApprox(map, kFloatTolerance));
  EXPECT_TRUE(centred.input_mean.cast<double>().isApprox(
      inputs.colwise().mean(), 1e-6));
  EXPECT_LT(cca::relative_prediction_error(centred, inputs, outputs), 1e-5);
  const cca::RegressionModel uncentred =
      cca::fit_regression(inputs, outputs, Options(false, true));
  EXPECT_GT(cca::relative_prediction_error(uncentred, inputs, outputs), 1e-2);

  // Wide and centred: the minimum-norm fit of the centred problem.
  const Eigen::MatrixXd wide =
      Gaussian(50, 200, rng).rowwise() + Gaussian(1, 200, rng).row(0);
  const Eigen::MatrixXd targets =
      Gaussian(50, 4, rng).rowwise() + Gaussian(1, 4, rng).row(0);
  const cca::RegressionModel model =
      cca::fit_regression(wide, targets, Options(true, false));
  EXPECT_EQ(model.rank, 49);
  EXPECT_TRUE(model.G.cast<double>().isApprox(
      MinimumNorm(wide.rowwise() - wide.colwise().mean(),
                  targets.rowwise() - targets.colwise().mean()),
      kFloatTolerance));
  EXPECT_LT(cca::relative_prediction_error(model, wide, targets), 1e-5);
}

TEST(FitRegression, RankDeficientColumnsAndRows) {
  std::mt19937 rng(35);
  // Tall with a duplicated, a scaled and a zero column: rank 10 of 13.
  const Eigen::MatrixXd base = Gaussian(300, 10, rng);
  Eigen::MatrixXd inputs(300, 13);
  inputs << base, base.col(0), Eigen::MatrixXd::Zero(300, 1), 2.0 * base.col(3);
  const Eigen::MatrixXd outputs = base * Gaussian(10, 4, rng);
  const cca::RegressionModel tall = cca::fit_regression(inputs, outputs);
  EXPECT_EQ(tall.input_rank, 10);
  EXPECT_TRUE(tall.G.allFinite());
  EXPECT_TRUE(tall.G.row(11).isZero(1e-6f));
  EXPECT_TRUE(tall.G.cast<double>().isApprox(MinimumNorm(inputs, outputs),
                                             kFloatTolerance));
  EXPECT_LT(cca::relative_prediction_error(tall, inputs, outputs), 1e-5);

  // Wide with the first 10 rows repeated (same outputs): rank 40 of 50.
  Eigen::MatrixXd rows = Gaussian(50, 200, rng);
  Eigen::MatrixXd targets = Gaussian(50, 3, rng);
  rows.bottomRows(10) = rows.topRows(10);
  targets.bottomRows(10) = targets.topRows(10);
  const cca::RegressionModel wide = cca::fit_regression(rows, targets);
  EXPECT_EQ(wide.input_rank, 40);
  EXPECT_TRUE(wide.G.cast<double>().isApprox(MinimumNorm(rows, targets),
                                             kFloatTolerance));
  EXPECT_LT(cca::relative_prediction_error(wide, rows, targets), 1e-5);
}

TEST(FitRegression, ZeroDataGiveZeroMap) {
  std::mt19937 rng(36);
  const Eigen::MatrixXd data = Gaussian(30, 80, rng);
  const Eigen::MatrixXd targets = Gaussian(30, 2, rng);
  const Eigen::MatrixXd zeros = Eigen::MatrixXd::Zero(30, 80);
  const cca::RegressionModel no_inputs = cca::fit_regression(zeros, targets);
  EXPECT_EQ(no_inputs.rank, 0);
  EXPECT_TRUE(no_inputs.G.isZero());
  EXPECT_EQ(no_inputs.G.rows(), 80);
  const cca::RegressionModel no_outputs =
      cca::fit_regression(data, Eigen::MatrixXd::Zero(30, 2));
  EXPECT_EQ(no_outputs.output_rank, 0);
  EXPECT_TRUE(no_outputs.G.isZero());
  EXPECT_EQ(cca::relative_prediction_error(no_outputs, data,
                                           Eigen::MatrixXd::Zero(30, 2)),
            0.0);
}

TEST(RegressionModel, PredictAgreesWithRowsAndBias) {
  std::mt19937 rng(37);
  const Eigen::MatrixXd inputs = Gaussian(40, 90, rng).array() + 3.0;
  const Eigen::MatrixXd outputs = Gaussian(40, 4, rng).array() - 1.0;
  const cca::RegressionModel model =
      cca::fit_regression(inputs, outputs, Options(true, false));
  const Eigen::MatrixXf residuals = Gaussian(5, 90, rng).cast<float>();
  const Eigen::MatrixXf rows = model.predict_rows(residuals);
  const Eigen::RowVectorXf first = model.predict(residuals.row(0));
  EXPECT_TRUE(first.isApprox(rows.row(0), 1e-5f));
  EXPECT_TRUE(first.isApprox(residuals.row(0) * model.G + model.bias(), 1e-5f));
  EXPECT_THROW(model.predict(Eigen::RowVectorXf::Zero(89)),
               std::invalid_argument);
  EXPECT_THROW(model.predict_rows(Eigen::MatrixXf::Zero(2, 91)),
               std::invalid_argument);
}

}  // namespace
