// Option and data checks reject nonsense before any work starts.

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "cca/correlation.h"
#include "cca/options.h"
#include "cca/regression.h"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(RegressionOptions, DefaultsPass) {
  EXPECT_NO_THROW(cca::RegressionOptions{}.Check());
  EXPECT_NO_THROW(cca::CorrelationOptions{}.Check());
}

TEST(RegressionOptions, RejectsNonsense) {
  auto rejects = [](auto edit) {
    cca::RegressionOptions options;
    edit(options);
    EXPECT_THROW(options.Check(), std::invalid_argument);
  };
  rejects([](cca::RegressionOptions& o) { o.energy_kept = 0.0; });
  rejects([](cca::RegressionOptions& o) { o.energy_kept = -0.5; });
  rejects([](cca::RegressionOptions& o) { o.energy_kept = 1.01; });
  rejects([](cca::RegressionOptions& o) { o.energy_kept = kNaN; });
  rejects([](cca::RegressionOptions& o) { o.ridge = -1e-3; });
  rejects([](cca::RegressionOptions& o) { o.ridge = kNaN; });
  rejects([](cca::RegressionOptions& o) {
    o.ridge = std::numeric_limits<double>::infinity();
  });
  rejects([](cca::RegressionOptions& o) { o.relative_tolerance = -1e-9; });
  rejects([](cca::RegressionOptions& o) { o.relative_tolerance = 1.0; });
  rejects([](cca::RegressionOptions& o) { o.relative_tolerance = kNaN; });
  rejects([](cca::RegressionOptions& o) { o.max_rank = -1; });

  cca::CorrelationOptions correlation;
  correlation.relative_tolerance = -1.0;
  EXPECT_THROW(correlation.Check(), std::invalid_argument);
}

TEST(RegressionOptions, RidgeCholeskyNeedsARidgeAndNoCuts) {
  cca::RegressionOptions options;
  options.solver = cca::RegressionSolver::kRidgeCholesky;
  EXPECT_THROW(options.Check(), std::invalid_argument);  // ridge = 0
  options.ridge = 1e-3;
  EXPECT_NO_THROW(options.Check());
  options.energy_kept = 0.99;
  EXPECT_THROW(options.Check(), std::invalid_argument);
  options.energy_kept = 1.0;
  options.max_rank = 10;
  EXPECT_THROW(options.Check(), std::invalid_argument);
  options.max_rank = 0;
  options.solver = static_cast<cca::RegressionSolver>(7);
  EXPECT_THROW(options.Check(), std::invalid_argument);
}

TEST(RegressionOptions, AutoPicksRidgeCholeskyOnlyWhereItGivesTheSameG) {
  using cca::RegressionSolver;
  cca::RegressionOptions options;  // ridge = 0: the spectral route only
  EXPECT_EQ(options.ResolvedSolver(50, 400), RegressionSolver::kSpectral);
  options.ridge = 1e-3;
  EXPECT_EQ(options.ResolvedSolver(50, 400), RegressionSolver::kRidgeCholesky);
  EXPECT_EQ(options.ResolvedSolver(400, 400), RegressionSolver::kRidgeCholesky);
  // Tall: some ρ < 1, where the unweighted spectral G differs.
  EXPECT_EQ(options.ResolvedSolver(401, 400), RegressionSolver::kSpectral);
  options.weight_by_correlation = true;
  EXPECT_EQ(options.ResolvedSolver(401, 400), RegressionSolver::kRidgeCholesky);
  options.energy_kept = 0.99;
  EXPECT_EQ(options.ResolvedSolver(50, 400), RegressionSolver::kSpectral);
  options.energy_kept = 1.0;
  options.max_rank = 5;
  EXPECT_EQ(options.ResolvedSolver(50, 400), RegressionSolver::kSpectral);
  // An explicit choice is kept.
  options.solver = RegressionSolver::kSpectral;
  options.max_rank = 0;
  EXPECT_EQ(options.ResolvedSolver(50, 400), RegressionSolver::kSpectral);
}

TEST(RegressionSolver, NamesRoundTrip) {
  for (const auto solver :
       {cca::RegressionSolver::kAuto, cca::RegressionSolver::kSpectral,
        cca::RegressionSolver::kRidgeCholesky}) {
    EXPECT_EQ(cca::parse_regression_solver(cca::regression_solver_name(solver)),
              solver);
  }
  EXPECT_STREQ(cca::regression_solver_name(cca::RegressionSolver::kRidgeCholesky),
               "ridge-cholesky");
  EXPECT_THROW(cca::parse_regression_solver("cholesky"), std::invalid_argument);
  EXPECT_THROW(cca::parse_regression_solver(nullptr), std::invalid_argument);
}

TEST(FitRegression, RejectsBadData) {
  const Eigen::MatrixXd inputs = Eigen::MatrixXd::Ones(10, 20);
  const Eigen::MatrixXd outputs = Eigen::MatrixXd::Ones(10, 3);
  const Eigen::MatrixXd short_outputs = Eigen::MatrixXd::Ones(9, 3);
  const Eigen::MatrixXf short_inputs = Eigen::MatrixXf::Ones(9, 20);
  EXPECT_THROW(cca::fit_regression(inputs, short_outputs),
               std::invalid_argument);
  EXPECT_THROW(cca::fit_regression(short_inputs, outputs),
               std::invalid_argument);
  EXPECT_THROW(cca::fit_regression(Eigen::MatrixXd(0, 20), Eigen::MatrixXd(0, 3)),
               std::invalid_argument);
  Eigen::MatrixXd poisoned = inputs;
  poisoned(3, 4) = kNaN;
  EXPECT_THROW(cca::fit_regression(poisoned, outputs), std::invalid_argument);
  cca::RegressionOptions ridge;  // the ridge-Cholesky route checks the same
  ridge.ridge = 1e-3;
  for (const double bad_value : {kNaN, std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity()}) {
    Eigen::MatrixXf bad_inputs = inputs.cast<float>();
    bad_inputs(9, 19) = static_cast<float>(bad_value);
    EXPECT_THROW(cca::fit_regression(bad_inputs, outputs, ridge), std::invalid_argument);
    Eigen::MatrixXd bad_outputs = outputs;
    bad_outputs(0, 2) = bad_value;
    EXPECT_THROW(cca::fit_regression(inputs, bad_outputs, ridge), std::invalid_argument);
  }
  cca::RegressionOptions bad;
  bad.energy_kept = 2.0;
  EXPECT_THROW(cca::fit_regression(inputs, outputs, bad), std::invalid_argument);

  EXPECT_THROW(cca::canonical_correlation(inputs, Eigen::MatrixXd::Ones(11, 3)),
               std::invalid_argument);
  const cca::RegressionModel model = cca::fit_regression(inputs, outputs);
  EXPECT_THROW(cca::relative_prediction_error(model, inputs, short_outputs),
               std::invalid_argument);
  const Eigen::MatrixXd too_wide = Eigen::MatrixXd::Ones(10, 21);
  EXPECT_THROW(cca::relative_prediction_error(model, too_wide, outputs),
               std::invalid_argument);
}

}  // namespace
