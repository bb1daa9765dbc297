// The Gram-route thin SVD and the blocked products it is built from, checked
// against Eigen's BDCSVD and against plain double products.

#include "cca/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cca/centered_products.h"
#include "random_data.h"

namespace {

using cca_test::Gaussian;
using cca_test::Orthonormal;

// rows × cols with singular values geometrically from 1 down to `smallest`.
Eigen::MatrixXd WithSpectrum(Eigen::Index rows, Eigen::Index cols,
                             double smallest, std::mt19937& rng) {
  const Eigen::Index k = std::min(rows, cols);
  Eigen::VectorXd sigma(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    sigma(i) = std::pow(smallest, static_cast<double>(i) /
                                      static_cast<double>(k - 1));
  }
  return Orthonormal(rows, k, rng) * sigma.asDiagonal() *
         Orthonormal(cols, k, rng).transpose();
}

void ExpectMatchesBdcsvd(const Eigen::MatrixXd& a) {
  const cca::ThinSvd svd = cca::thin_svd(a, 1e-6);
  const Eigen::VectorXd reference =
      cca_test::SingularValues(a);
  const Eigen::Index k = std::min(a.rows(), a.cols());
  ASSERT_EQ(svd.sigma.size(), k);
  // The Gram route's relative error on σ_i is ~ε(σ_max/σ_i)²: 2e-8 at 1e-4.
  EXPECT_TRUE(svd.sigma.cwiseQuotient(reference.head(k))
                  .isApprox(Eigen::VectorXd::Ones(k), 1e-6));
  EXPECT_TRUE((svd.U * svd.sigma.asDiagonal() * svd.V.transpose())
                  .isApprox(a, 1e-10));
  // Short-side vectors come from the eigensolver (orthonormal to ε); the
  // long side, A·x/σ, loses orthogonality as ε(σ_max/σ_min)² = 2e-8.
  const bool wide = a.rows() <= a.cols();
  const Eigen::MatrixXd& short_side = wide ? svd.U : svd.V;
  const Eigen::MatrixXd& long_side = wide ? svd.V : svd.U;
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(k, k);
  EXPECT_TRUE((short_side.transpose() * short_side).isApprox(identity, 1e-12));
  EXPECT_TRUE((long_side.transpose() * long_side).isApprox(identity, 1e-6));
}

TEST(ThinSvd, MatchesBdcsvdForWideAndTall) {
  std::mt19937 rng(11);
  ExpectMatchesBdcsvd(WithSpectrum(40, 300, 1e-4, rng));
  ExpectMatchesBdcsvd(WithSpectrum(300, 40, 1e-4, rng));
}

TEST(ThinSvd, DropsValuesBelowTolerance) {
  std::mt19937 rng(12);
  const Eigen::MatrixXd low_rank = Gaussian(40, 7, rng) * Gaussian(7, 300, rng);
  EXPECT_EQ(cca::thin_svd(low_rank, 1e-6).sigma.size(), 7);
  EXPECT_EQ(cca::thin_svd(low_rank.transpose(), 1e-6).sigma.size(), 7);

  const Eigen::Vector3d sigma(1.0, 1e-3, 1e-8);
  const Eigen::MatrixXd a = Orthonormal(30, 3, rng) * sigma.asDiagonal() *
                            Orthonormal(50, 3, rng).transpose();
  EXPECT_EQ(cca::thin_svd(a, 1e-6).sigma.size(), 2);
  EXPECT_EQ(cca::thin_svd(a, 1e-2).sigma.size(), 1);
  // Below kGramToleranceFloor a request is raised to it: 1e-8 is never kept.
  EXPECT_EQ(cca::thin_svd(a, 0.0).sigma.size(), 2);
}

TEST(ThinSvd, ZeroMatrixHasRankZero) {
  const cca::ThinSvd svd = cca::thin_svd(Eigen::MatrixXd::Zero(5, 9), 1e-6);
  EXPECT_EQ(svd.sigma.size(), 0);
  EXPECT_EQ(svd.U.rows(), 5);
  EXPECT_EQ(svd.V.rows(), 9);
}

TEST(TruncatedRank, KeepsEnergyThenCaps) {
  const Eigen::Vector3d sigma(3.0, 2.0, 1.0);  // σ²: 9, 4, 1 of 14
  EXPECT_EQ(cca::truncated_rank(sigma, 1.0, 0), 3);
  EXPECT_EQ(cca::truncated_rank(sigma, 0.5, 0), 1);   // 9/14 = 0.64
  EXPECT_EQ(cca::truncated_rank(sigma, 0.9, 0), 2);   // 13/14 = 0.93
  EXPECT_EQ(cca::truncated_rank(sigma, 0.95, 0), 3);
  EXPECT_EQ(cca::truncated_rank(sigma, 1.0, 2), 2);
  EXPECT_EQ(cca::truncated_rank(sigma, 0.5, 2), 1);
  EXPECT_EQ(cca::truncated_rank(Eigen::VectorXd(), 0.5, 2), 0);
}

// Sizes that are not multiples of the 256-column block.
TEST(CenteredProducts, MatchDirectDoubleProducts) {
  std::mt19937 rng(13);
  const Eigen::MatrixXf wide = Gaussian(7, 600, rng).cast<float>();
  const Eigen::MatrixXf tall = Gaussian(600, 7, rng).cast<float>();
  const Eigen::MatrixXd y = Gaussian(7, 3, rng);

  const Eigen::RowVectorXd wide_mean = cca::column_means(wide);
  EXPECT_TRUE(wide_mean.isApprox(wide.cast<double>().colwise().mean(), 1e-12));
  const Eigen::MatrixXd a = wide.cast<double>().rowwise() - wide_mean;
  const Eigen::MatrixXd row_gram = cca::centered_row_gram(wide, wide_mean);
  EXPECT_TRUE(Eigen::MatrixXd(row_gram.triangularView<Eigen::Lower>())
                  .isApprox(Eigen::MatrixXd(
                                (a * a.transpose()).triangularView<Eigen::Lower>()),
                            1e-12));
  EXPECT_TRUE(cca::centered_transpose_times(wide, wide_mean, y)
                  .isApprox(a.transpose() * y, 1e-12));

  const Eigen::RowVectorXd tall_mean = cca::column_means(tall);
  const Eigen::MatrixXd b = tall.cast<double>().rowwise() - tall_mean;
  const Eigen::MatrixXd column_gram = cca::centered_column_gram(tall, tall_mean);
  EXPECT_TRUE(Eigen::MatrixXd(column_gram.triangularView<Eigen::Lower>())
                  .isApprox(Eigen::MatrixXd(
                                (b.transpose() * b).triangularView<Eigen::Lower>()),
                            1e-12));
}

}  // namespace
