// canonical_correlation against theory (a latent model with known ρ), against
// the textbook eigenproblem Σ11⁻¹Σ12Σ22⁻¹Σ21, and against its own constraints.

#include "cca/correlation.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "random_data.h"

namespace {

using cca_test::Gaussian;

// Canonical correlations as square roots of the eigenvalues of
// Σ11⁻¹Σ12Σ22⁻¹Σ21, symmetrised with Σ11 = L Lᵀ; descending, k of them.
Eigen::VectorXd EigenproblemCorrelations(const Eigen::MatrixXd& q1,
                                         const Eigen::MatrixXd& q2,
                                         Eigen::Index k) {
  const Eigen::MatrixXd a1 = q1.rowwise() - q1.colwise().mean();
  const Eigen::MatrixXd a2 = q2.rowwise() - q2.colwise().mean();
  const Eigen::MatrixXd s11 = a1.transpose() * a1;
  const Eigen::MatrixXd s12 = a1.transpose() * a2;
  const Eigen::MatrixXd s22 = a2.transpose() * a2;
  const Eigen::LLT<Eigen::MatrixXd> l11(s11);
  const Eigen::MatrixXd b =
      l11.matrixL().solve(s12 * Eigen::LLT<Eigen::MatrixXd>(s22).solve(
                                    s12.transpose()));
  const Eigen::MatrixXd m = l11.matrixL().solve(b.transpose());  // L⁻¹(…)L⁻ᵀ
  const Eigen::VectorXd rho_squared =
      cca_test::SymmetricEigenvalues(m);
  return rho_squared.reverse().head(k).cwiseMax(0.0).cwiseSqrt();
}

void ExpectConstraints(const Eigen::MatrixXd& q1, const Eigen::MatrixXd& q2,
                       const cca::CcaResult& cca) {
  const Eigen::MatrixXd z1 = (q1.rowwise() - cca.mean1) * cca.W1;
  const Eigen::MatrixXd z2 = (q2.rowwise() - cca.mean2) * cca.W2;
  const Eigen::Index k = cca.correlations.size();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(k, k);
  EXPECT_TRUE((z1.transpose() * z1).isApprox(identity, 1e-9));
  EXPECT_TRUE((z2.transpose() * z2).isApprox(identity, 1e-9));
  EXPECT_TRUE((z1.transpose() * z2)
                  .isApprox(Eigen::MatrixXd(cca.correlations.asDiagonal()),
                            1e-9));
}

// x_j = z_j + a·e_j and y_j = z_j + a·f_j with unit-variance independent
// z, e, f have ρ_j = 1/(1 + a²); padded with independent columns and mixed by
// invertible maps, to which CCA is blind.
TEST(CanonicalCorrelation, RecoversLatentCorrelations) {
  std::mt19937 rng(21);
  const Eigen::Index m = 50000;
  const Eigen::Vector3d rho(0.9, 0.7, 0.4);
  const Eigen::MatrixXd z = Gaussian(m, 3, rng);
  const Eigen::ArrayXd a = (rho.array().inverse() - 1.0).sqrt();
  Eigen::MatrixXd set1(m, 6);
  Eigen::MatrixXd set2(m, 4);
  set1 << z + Gaussian(m, 3, rng) * a.matrix().asDiagonal(), Gaussian(m, 3, rng);
  set2 << z + Gaussian(m, 3, rng) * a.matrix().asDiagonal(), Gaussian(m, 1, rng);
  const Eigen::MatrixXd q1 = set1 * Gaussian(6, 6, rng);
  const Eigen::MatrixXd q2 = set2 * Gaussian(4, 4, rng);

  const cca::CcaResult cca = cca::canonical_correlation(q1, q2);
  ASSERT_EQ(cca.correlations.size(), 4);
  EXPECT_EQ(cca.rank1, 6);
  EXPECT_EQ(cca.rank2, 4);
  // Sampling error of ρ̂ is ≈ (1 − ρ²)/√m ≤ 0.004 here.
  EXPECT_LT((cca.correlations.head(3) - rho).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LT(cca.correlations(3), 0.03);
  ExpectConstraints(q1, q2, cca);
}

TEST(CanonicalCorrelation, MatchesGeneralizedEigenproblem) {
  std::mt19937 rng(22);
  const Eigen::MatrixXd q1 = Gaussian(2000, 5, rng) * Gaussian(5, 5, rng);
  const Eigen::MatrixXd q2 =
      q1 * Gaussian(5, 3, rng) + 3.0 * Gaussian(2000, 3, rng);
  const cca::CcaResult cca = cca::canonical_correlation(q1, q2);
  ASSERT_EQ(cca.correlations.size(), 3);
  EXPECT_TRUE(cca.correlations.isApprox(EigenproblemCorrelations(q1, q2, 3),
                                        1e-10));
  ExpectConstraints(q1, q2, cca);
}

// n ≥ m − 1: U1 spans every centred direction, so every ρ is 1 (the
// tracker's regime, paper §3.2's "ρ ≈ 1").
TEST(CanonicalCorrelation, WideDataHasUnitCorrelations) {
  std::mt19937 rng(23);
  const Eigen::MatrixXd q1 = Gaussian(40, 100, rng);
  const Eigen::MatrixXd q2 = Gaussian(40, 5, rng);
  const cca::CcaResult cca = cca::canonical_correlation(q1, q2);
  EXPECT_EQ(cca.rank1, 39);  // centring removes one direction
  ASSERT_EQ(cca.correlations.size(), 5);
  EXPECT_TRUE(cca.correlations.isApprox(Eigen::VectorXd::Ones(5), 1e-10));
  ExpectConstraints(q1, q2, cca);
}

TEST(CanonicalCorrelation, InvariantToRowOffsets) {
  std::mt19937 rng(24);
  const Eigen::MatrixXd q1 = Gaussian(500, 6, rng);
  const Eigen::MatrixXd q2 = q1.leftCols(3) + Gaussian(500, 3, rng);
  const Eigen::RowVectorXd offset1 = 100.0 * Gaussian(1, 6, rng);
  const Eigen::RowVectorXd offset2 = -50.0 * Gaussian(1, 3, rng);
  const cca::CcaResult plain = cca::canonical_correlation(q1, q2);
  const Eigen::MatrixXd shifted1 = q1.rowwise() + offset1;
  const Eigen::MatrixXd shifted2 = q2.rowwise() + offset2;
  const cca::CcaResult shifted = cca::canonical_correlation(shifted1, shifted2);
  EXPECT_TRUE(shifted.correlations.isApprox(plain.correlations, 1e-10));
  EXPECT_TRUE(shifted.mean1.isApprox(q1.colwise().mean() + offset1, 1e-10));
  ExpectConstraints(shifted1, shifted2, shifted);
}

// Duplicated and zero columns add nothing: same correlations as the clean
// data, ranks reported as the clean data's, no NaN.
TEST(CanonicalCorrelation, RankDeficientColumns) {
  std::mt19937 rng(25);
  const Eigen::MatrixXd clean1 = Gaussian(300, 4, rng);
  const Eigen::MatrixXd clean2 = clean1 * Gaussian(4, 2, rng) + Gaussian(300, 2, rng);
  Eigen::MatrixXd q1(300, 7);
  q1 << clean1, clean1.col(0), Eigen::MatrixXd::Zero(300, 1), 2.0 * clean1.col(2);
  Eigen::MatrixXd q2(300, 3);
  q2 << clean2, -clean2.col(1);

  const cca::CcaResult cca = cca::canonical_correlation(q1, q2);
  EXPECT_EQ(cca.rank1, 4);
  EXPECT_EQ(cca.rank2, 2);
  EXPECT_TRUE(cca.W1.allFinite());
  EXPECT_TRUE(cca.W2.allFinite());
  EXPECT_TRUE(cca.correlations.isApprox(
      cca::canonical_correlation(clean1, clean2).correlations, 1e-10));
  ExpectConstraints(q1, q2, cca);
}

TEST(CanonicalCorrelation, ConstantDataHasRankZero) {
  std::mt19937 rng(26);
  const Eigen::MatrixXd q1 = Eigen::MatrixXd::Constant(20, 3, 4.0);
  const Eigen::MatrixXd q2 = Gaussian(20, 2, rng);
  const cca::CcaResult cca = cca::canonical_correlation(q1, q2);
  EXPECT_EQ(cca.rank1, 0);
  EXPECT_EQ(cca.correlations.size(), 0);
  EXPECT_EQ(cca.W1.rows(), 3);
}

}  // namespace
