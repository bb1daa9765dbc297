#include "cca/centered_products.h"

#include <algorithm>

namespace cca {
namespace {

// Bounds the double copy to rows×256 (650 KB at 317 rows). Block sizes from
// 64 to 1024 measured within noise of each other for the 317×6912 Gram.
constexpr Eigen::Index kBlock = 256;

// Centred double copies of column (or row) blocks of x, written into one
// buffer reused for every block: a fresh 650 KB allocation per block costs an
// mmap and its page faults each time, which measured slower than the copy.
template <typename Scalar>
class CenteredBlocks {
 public:
  CenteredBlocks(const DataMatrix<Scalar>& x, const Eigen::RowVectorXd& mean,
                 bool by_rows)
      : x_(x),
        mean_(mean),
        buffer_(by_rows ? std::min(kBlock, x.rows()) : x.rows(),
                by_rows ? x.cols() : std::min(kBlock, x.cols())) {}

  auto Columns(Eigen::Index first, Eigen::Index count) {
    auto block = buffer_.leftCols(count);
    block = x_.middleCols(first, count).template cast<double>().rowwise() -
            mean_.segment(first, count);
    return block;
  }

  auto Rows(Eigen::Index first, Eigen::Index count) {
    auto block = buffer_.topRows(count);
    block = x_.middleRows(first, count).template cast<double>().rowwise() -
            mean_;
    return block;
  }

 private:
  const DataMatrix<Scalar>& x_;
  const Eigen::RowVectorXd& mean_;
  Eigen::MatrixXd buffer_;
};

}  // namespace

template <typename Scalar>
Eigen::RowVectorXd column_means(const DataMatrix<Scalar>& x) {
  Eigen::RowVectorXd mean(x.cols());
  if (x.rows() == 0) return mean.setZero();
  for (Eigen::Index j = 0; j < x.cols(); j += kBlock) {
    const Eigen::Index count = std::min(kBlock, x.cols() - j);
    mean.segment(j, count) =
        x.middleCols(j, count).template cast<double>().colwise().mean();
  }
  return mean;
}

template <typename Scalar>
Eigen::MatrixXd centered_row_gram(const DataMatrix<Scalar>& x,
                                  const Eigen::RowVectorXd& mean) {
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(x.rows(), x.rows());
  CenteredBlocks<Scalar> blocks(x, mean, false);
  for (Eigen::Index j = 0; j < x.cols(); j += kBlock) {
    const Eigen::Index count = std::min(kBlock, x.cols() - j);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(blocks.Columns(j, count));
  }
  return gram;
}

template <typename Scalar>
Eigen::MatrixXd centered_column_gram(const DataMatrix<Scalar>& x,
                                     const Eigen::RowVectorXd& mean) {
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(x.cols(), x.cols());
  CenteredBlocks<Scalar> blocks(x, mean, true);
  for (Eigen::Index i = 0; i < x.rows(); i += kBlock) {
    const Eigen::Index count = std::min(kBlock, x.rows() - i);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(
        blocks.Rows(i, count).transpose());
  }
  return gram;
}

template <typename Scalar>
Eigen::MatrixXd centered_transpose_times(const DataMatrix<Scalar>& x,
                                         const Eigen::RowVectorXd& mean,
                                         const Eigen::MatrixXd& y) {
  Eigen::MatrixXd product(x.cols(), y.cols());
  CenteredBlocks<Scalar> blocks(x, mean, false);
  for (Eigen::Index j = 0; j < x.cols(); j += kBlock) {
    const Eigen::Index count = std::min(kBlock, x.cols() - j);
    product.middleRows(j, count).noalias() =
        blocks.Columns(j, count).transpose() * y;
  }
  return product;
}

template <typename Scalar>
Eigen::MatrixXd centered_times(const DataMatrix<Scalar>& x,
                               const Eigen::RowVectorXd& mean,
                               const Eigen::MatrixXd& z) {
  Eigen::MatrixXd product = Eigen::MatrixXd::Zero(x.rows(), z.cols());
  CenteredBlocks<Scalar> blocks(x, mean, false);
  for (Eigen::Index j = 0; j < x.cols(); j += kBlock) {
    const Eigen::Index count = std::min(kBlock, x.cols() - j);
    product.noalias() += blocks.Columns(j, count) * z.middleRows(j, count);
  }
  return product;
}

#define CCA_INSTANTIATE_CENTERED_PRODUCTS(Scalar)                           \
  template Eigen::RowVectorXd column_means(const DataMatrix<Scalar>&);      \
  template Eigen::MatrixXd centered_row_gram(const DataMatrix<Scalar>&,     \
                                             const Eigen::RowVectorXd&);    \
  template Eigen::MatrixXd centered_column_gram(const DataMatrix<Scalar>&,  \
                                                const Eigen::RowVectorXd&); \
  template Eigen::MatrixXd centered_times(const DataMatrix<Scalar>&,        \
                                          const Eigen::RowVectorXd&,        \
                                          const Eigen::MatrixXd&);          \
  template Eigen::MatrixXd centered_transpose_times(                        \
      const DataMatrix<Scalar>&, const Eigen::RowVectorXd&,                 \
      const Eigen::MatrixXd&);
CCA_INSTANTIATE_CENTERED_PRODUCTS(float)
CCA_INSTANTIATE_CENTERED_PRODUCTS(double)
#undef CCA_INSTANTIATE_CENTERED_PRODUCTS

}  // namespace cca
