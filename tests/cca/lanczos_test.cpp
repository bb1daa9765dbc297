// largest_eigenvalue (cca/lanczos.h) against SelfAdjointEigenSolver on
// matrices with known spectra: decaying, clustered at the top, flat, rank one,
// zero; it reads only the lower triangle and rejects bad input.

#include "cca/lanczos.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "random_data.h"

namespace {

using cca_test::Orthonormal;

// Q·diag(values)·Qᵀ for a random orthonormal Q.
Eigen::MatrixXd WithSpectrum(const Eigen::VectorXd& values, std::mt19937& rng) {
  const Eigen::MatrixXd q = Orthonormal(values.size(), values.size(), rng);
  return q * values.asDiagonal() * q.transpose();
}

double LargestByEigensolver(const Eigen::MatrixXd& symmetric) {
  return cca_test::SymmetricEigenvalues(symmetric).maxCoeff();
}

TEST(Lanczos, FindsTheTopOfADecayingSpectrumInFewSteps) {
  std::mt19937 rng(3);
  Eigen::VectorXd values(150);
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    values(i) = 40.0 * std::pow(0.9, static_cast<double>(i));
  }
  const Eigen::MatrixXd k = WithSpectrum(values, rng);
  const cca::LanczosResult top = cca::largest_eigenvalue(k);
  EXPECT_TRUE(top.converged);
  EXPECT_LT(top.steps, 40);
  EXPECT_NEAR(top.value, LargestByEigensolver(k), 1e-9 * 40.0);
}

TEST(Lanczos, ClusteredTopStillGivesTheValue) {
  std::mt19937 rng(5);
  Eigen::VectorXd values = Eigen::VectorXd::LinSpaced(80, 0.0, 0.5);
  values(79) = 1.0;
  values(78) = 1.0 - 1e-9;
  values(77) = 1.0 - 2e-9;
  const Eigen::MatrixXd k = WithSpectrum(values, rng);
  const cca::LanczosResult top = cca::largest_eigenvalue(k);
  EXPECT_TRUE(top.converged);
  EXPECT_NEAR(top.value, 1.0, 1e-8);
}

TEST(Lanczos, ReadsOnlyTheLowerTriangle) {
  std::mt19937 rng(7);
  Eigen::VectorXd values = Eigen::VectorXd::LinSpaced(30, 0.1, 3.0);
  const Eigen::MatrixXd k = WithSpectrum(values, rng);
  Eigen::MatrixXd lower = k;
  lower.triangularView<Eigen::StrictlyUpper>().setConstant(1e6);
  EXPECT_NEAR(cca::largest_eigenvalue(lower).value, 3.0, 1e-9);
}

TEST(Lanczos, SmallAndDegenerateMatrices) {
  EXPECT_EQ(cca::largest_eigenvalue(Eigen::MatrixXd(0, 0)).value, 0.0);
  const cca::LanczosResult zero =
      cca::largest_eigenvalue(Eigen::MatrixXd::Zero(20, 20));
  EXPECT_TRUE(zero.converged);
  EXPECT_EQ(zero.value, 0.0);
  EXPECT_NEAR(cca::largest_eigenvalue(Eigen::MatrixXd::Constant(1, 1, 5.0)).value,
              5.0, 1e-12);
  // Rank one: v·vᵀ has the single eigenvalue ‖v‖².
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(25, -1.0, 2.0);
  const cca::LanczosResult rank_one = cca::largest_eigenvalue(v * v.transpose());
  EXPECT_TRUE(rank_one.converged);
  EXPECT_NEAR(rank_one.value, v.squaredNorm(), 1e-10 * v.squaredNorm());
  // A multiple of the identity: the first Krylov vector is an eigenvector.
  const cca::LanczosResult identity =
      cca::largest_eigenvalue(2.0 * Eigen::MatrixXd::Identity(40, 40));
  EXPECT_EQ(identity.steps, 1);
  EXPECT_NEAR(identity.value, 2.0, 1e-12);
}

TEST(Lanczos, StopsAtMaxStepsBelowTheTopAndSaysSo) {
  std::mt19937 rng(9);
  const Eigen::MatrixXd k =
      WithSpectrum(Eigen::VectorXd::LinSpaced(200, 1.0, 2.0), rng);
  cca::LanczosOptions options;
  options.max_steps = 3;
  const cca::LanczosResult top = cca::largest_eigenvalue(k, options);
  EXPECT_FALSE(top.converged);
  EXPECT_EQ(top.steps, 3);
  EXPECT_LE(top.value, 2.0 + 1e-12);  // Ritz values never exceed λ_max
  EXPECT_GT(top.value, 1.5);
  // With every step the Krylov space is the whole space: exact.
  options.max_steps = 200;
  const cca::LanczosResult all = cca::largest_eigenvalue(k, options);
  EXPECT_TRUE(all.converged);
  EXPECT_NEAR(all.value, 2.0, 1e-9);
}

TEST(Lanczos, RejectsBadInput) {
  EXPECT_THROW(cca::largest_eigenvalue(Eigen::MatrixXd::Zero(3, 4)),
               std::invalid_argument);
  Eigen::MatrixXd poisoned = Eigen::MatrixXd::Identity(4, 4);
  poisoned(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(cca::largest_eigenvalue(poisoned), std::invalid_argument);
  cca::LanczosOptions bad;
  bad.max_steps = 0;
  EXPECT_THROW(cca::largest_eigenvalue(Eigen::MatrixXd::Identity(3, 3), bad),
               std::invalid_argument);
  bad = {};
  bad.relative_tolerance = 0.0;
  EXPECT_THROW(bad.Check(), std::invalid_argument);
}

}  // namespace
