// With n ≫ m the plain fit interpolates the training set, noise included;
// cutting (energy_kept, max_rank) or damping (ridge) A1's spectrum must
// predict held-out samples better. Mimics the tracker: a few latent factors
// drive both residuals and states, plus a spread of weak nuisance directions.

#include <gtest/gtest.h>

#include <cmath>

#include "cca/regression.h"
#include "random_data.h"

namespace {

using cca_test::Gaussian;

struct Problem {
  Eigen::MatrixXd train_inputs, train_outputs, test_inputs, test_outputs;
};

Problem MakeProblemOnce() {
  std::mt19937 rng(41);
  const Eigen::Index n = 3000, p = 5, factors = 8, nuisance = 150;
  const Eigen::MatrixXd patterns = Gaussian(factors, n, rng);
  const Eigen::MatrixXd effects = Gaussian(factors, p, rng);
  const Eigen::MatrixXd nuisance_patterns = Gaussian(nuisance, n, rng);
  Eigen::VectorXd scale(nuisance);
  for (Eigen::Index i = 0; i < nuisance; ++i) {
    scale(i) = 0.5 * std::pow(1e-3, static_cast<double>(i) /
                                        static_cast<double>(nuisance - 1));
  }
  auto sample = [&](Eigen::Index m, Eigen::MatrixXd& inputs,
                    Eigen::MatrixXd& outputs) {
    const Eigen::MatrixXd latent = Gaussian(m, factors, rng);
    inputs = latent * patterns +
             Gaussian(m, nuisance, rng) * scale.asDiagonal() * nuisance_patterns +
             1e-3 * Gaussian(m, n, rng);
    outputs = latent * effects + 0.3 * Gaussian(m, p, rng);
  };
  Problem problem;
  sample(200, problem.train_inputs, problem.train_outputs);
  sample(400, problem.test_inputs, problem.test_outputs);
  return problem;
}

const Problem& MakeProblem() {
  static const Problem problem = MakeProblemOnce();
  return problem;
}

double HeldOutError(const Problem& problem,
                    const cca::RegressionOptions& options) {
  const cca::RegressionModel model = cca::fit_regression(
      problem.train_inputs, problem.train_outputs, options);
  return cca::relative_prediction_error(model, problem.test_inputs,
                                        problem.test_outputs);
}

TEST(Regularization, BeatsMinimumNormOnHeldOutSamples) {
  const Problem& problem = MakeProblem();
  const cca::RegressionModel plain =
      cca::fit_regression(problem.train_inputs, problem.train_outputs);
  EXPECT_EQ(plain.rank, 200);
  EXPECT_LT(cca::relative_prediction_error(plain, problem.train_inputs,
                                           problem.train_outputs),
            1e-4);
  const double plain_error = HeldOutError(problem, {});
  // Output noise alone gives ≈ 0.3/√(8 + 0.09) ≈ 0.105; plain gets ≈ 0.21.
  SCOPED_TRACE(testing::Message() << "plain held-out error " << plain_error);

  cca::RegressionOptions energy;
  energy.energy_kept = 0.99;
  cca::RegressionOptions ridge;
  ridge.ridge = 1e-2;
  cca::RegressionOptions capped;
  capped.max_rank = 16;
  cca::RegressionOptions capped_weighted = capped;
  capped_weighted.weight_by_correlation = true;
  for (const cca::RegressionOptions& options :
       {energy, ridge, capped, capped_weighted}) {
    const double error = HeldOutError(problem, options);
    SCOPED_TRACE(testing::Message()
                 << "energy " << options.energy_kept << " ridge "
                 << options.ridge << " max_rank " << options.max_rank
                 << " weighted " << options.weight_by_correlation
                 << ": held-out error " << error);
    EXPECT_LT(error, 0.75 * plain_error);
  }
}

TEST(Regularization, TruncationAndDampingShrinkG) {
  const Problem& problem = MakeProblem();
  const double plain_norm =
      cca::fit_regression(problem.train_inputs, problem.train_outputs)
          .G.norm();
  cca::RegressionOptions energy;
  energy.energy_kept = 0.99;
  const cca::RegressionModel cut = cca::fit_regression(
      problem.train_inputs, problem.train_outputs, energy);
  EXPECT_LT(cut.rank, 200);
  EXPECT_EQ(cut.input_rank, 200);
  EXPECT_LT(cut.G.norm(), plain_norm);
  cca::RegressionOptions ridge;
  ridge.ridge = 1e-2;
  EXPECT_LT(cca::fit_regression(problem.train_inputs, problem.train_outputs,
                                ridge)
                .G.norm(),
            plain_norm);
}

}  // namespace
