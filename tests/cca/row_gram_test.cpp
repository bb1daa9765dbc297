// row_gram_float_blocks (cca/row_gram.h), both kernels, against the double
// Gram of centered_products.h on awkward sizes (rows around the 16-row tile,
// columns around the 128-column block), centred and not, and on row subsets.

#include "cca/row_gram.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "cca/centered_products.h"
#include "random_data.h"

namespace {

using cca_test::Gaussian;

std::vector<cca::RowGramKernel> Kernels() {
  std::vector<cca::RowGramKernel> out{cca::RowGramKernel::kPortable};
  if (cca::avx2_row_gram_available()) out.push_back(cca::RowGramKernel::kAvx2);
  return out;
}

const char* Name(cca::RowGramKernel kernel) {
  return kernel == cca::RowGramKernel::kAvx2 ? "avx2" : "portable";
}

// Float sums over 128 columns: ~1e-6 of the largest entry, bounded at 1e-5.
void ExpectCloseLower(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  ASSERT_EQ(got.rows(), want.rows());
  ASSERT_EQ(got.cols(), want.cols());
  const double scale = want.cwiseAbs().maxCoeff();
  const Eigen::MatrixXd difference =
      Eigen::MatrixXd(got.triangularView<Eigen::Lower>()) -
      Eigen::MatrixXd(want.triangularView<Eigen::Lower>());
  EXPECT_LE(difference.cwiseAbs().maxCoeff(), 1e-5 * scale);
  EXPECT_TRUE(Eigen::MatrixXd(got.triangularView<Eigen::StrictlyUpper>()).isZero(0.0));
}

TEST(RowGram, MatchesTheDoubleGramOnAwkwardSizes) {
  std::mt19937 rng(11);
  for (const Eigen::Index m : {1, 7, 16, 17, 40, 75}) {
    for (const Eigen::Index n : {1, 5, 127, 128, 129, 300}) {
      const Eigen::MatrixXf x = Gaussian(m, n, rng).cast<float>();
      const Eigen::RowVectorXd zero = Eigen::RowVectorXd::Zero(n);
      const Eigen::MatrixXd want = cca::centered_row_gram(x, zero);
      for (const cca::RowGramKernel kernel : Kernels()) {
        SCOPED_TRACE(testing::Message() << m << "x" << n << " " << Name(kernel));
        ExpectCloseLower(cca::row_gram_float_blocks(x, zero, kernel), want);
      }
    }
  }
}

TEST(RowGram, CentresInDoubleBeforeRounding) {
  // An offset of 100 on unit noise: centring after the float products would
  // lose the noise's digits; the kernels subtract μ first.
  std::mt19937 rng(13);
  const Eigen::MatrixXf x =
      (Gaussian(33, 260, rng).array() + 100.0).matrix().cast<float>();
  const Eigen::RowVectorXd mean = cca::column_means(x);
  const Eigen::MatrixXd want = cca::centered_row_gram(x, mean);
  for (const cca::RowGramKernel kernel : Kernels()) {
    SCOPED_TRACE(Name(kernel));
    ExpectCloseLower(cca::row_gram_float_blocks(x, mean, kernel), want);
  }
}

TEST(RowGram, RowSubsetIsTheGramOfThoseRowsInThatOrder) {
  std::mt19937 rng(17);
  const Eigen::MatrixXf x = Gaussian(30, 200, rng).cast<float>();
  const Eigen::RowVectorXd zero = Eigen::RowVectorXd::Zero(200);
  const Eigen::MatrixXd full =
      Eigen::MatrixXd(cca::centered_row_gram(x, zero).selfadjointView<Eigen::Lower>());
  const std::vector<Eigen::Index> rows{29, 3, 4, 17, 0};
  const Eigen::MatrixXd want = full(rows, rows);
  for (const cca::RowGramKernel kernel : Kernels()) {
    SCOPED_TRACE(Name(kernel));
    ExpectCloseLower(cca::row_gram_float_blocks(x, zero, rows, kernel), want);
  }
  EXPECT_EQ(cca::row_gram_float_blocks(x, zero, std::vector<Eigen::Index>{}).size(), 0);
}

TEST(RowGram, KernelsAgreeWithEachOther) {
  if (!cca::avx2_row_gram_available()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
  std::mt19937 rng(19);
  const Eigen::MatrixXf x = Gaussian(90, 700, rng).cast<float>();
  const Eigen::RowVectorXd zero = Eigen::RowVectorXd::Zero(700);
  ExpectCloseLower(cca::row_gram_float_blocks(x, zero, cca::RowGramKernel::kAvx2),
                   cca::row_gram_float_blocks(x, zero, cca::RowGramKernel::kPortable));
}

TEST(RowGram, RejectsBadArguments) {
  const Eigen::MatrixXf x = Eigen::MatrixXf::Ones(4, 6);
  EXPECT_THROW(cca::row_gram_float_blocks(x, Eigen::RowVectorXd::Zero(5)),
               std::invalid_argument);
  const std::vector<Eigen::Index> outside{0, 4};
  EXPECT_THROW(cca::row_gram_float_blocks(x, Eigen::RowVectorXd::Zero(6), outside),
               std::invalid_argument);
  if (!cca::avx2_row_gram_available()) {
    EXPECT_THROW(cca::row_gram_float_blocks(x, Eigen::RowVectorXd::Zero(6),
                                            cca::RowGramKernel::kAvx2),
                 std::logic_error);
  }
}

}  // namespace
