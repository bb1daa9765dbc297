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
