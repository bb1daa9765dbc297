#include "cca/centered_products.h"

#include <algorithm>

namespace cca {
namespace {

// 256 double columns of a 317-row matrix are ~650 KB: the block stays in L2
// while the product streams over it. Measured no faster at 128 or 512.
constexpr Eigen::Index kBlock = 256;

template <typename Scalar>
Eigen::MatrixXd CenteredColumns(const DataMatrix<Scalar>& x,
                                const Eigen::RowVectorXd& mean,
                                Eigen::Index first, Eigen::Index count) {
  return x.middleCols(first, count).template cast<double>().rowwise() -
         mean.segment(first, count);
}

template <typename Scalar>
Eigen::MatrixXd CenteredRows(const DataMatrix<Scalar>& x,
                             const Eigen::RowVectorXd& mean, Eigen::Index first,
                             Eigen::Index count) {
  return x.middleRows(first, count).template cast<double>().rowwise() - mean;
}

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
  for (Eigen::Index j = 0; j < x.cols(); j += kBlock) {
    const Eigen::Index count = std::min(kBlock, x.cols() - j);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(
        CenteredColumns(x, mean, j, count));
  }
  return gram;
}

template <typename Scalar>
Eigen::MatrixXd centered_column_gram(const DataMatrix<Scalar>& x,
                                     const Eigen::RowVectorXd& mean) {
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(x.cols(), x.cols());
  for (Eigen::Index i = 0; i < x.rows(); i += kBlock) {
    const Eigen::Index count = std::min(kBlock, x.rows() - i);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(
        CenteredRows(x, mean, i, count).transpose());
  }
  return gram;
}

template <typename Scalar>
Eigen::MatrixXd centered_transpose_times(const DataMatrix<Scalar>& x,
                                         const Eigen::RowVectorXd& mean,
                                         const Eigen::MatrixXd& y) {
  Eigen::MatrixXd product(x.cols(), y.cols());
  for (Eigen::Index j = 0; j < x.cols(); j += kBlock) {
    const Eigen::Index count = std::min(kBlock, x.cols() - j);
    product.middleRows(j, count).noalias() =
        CenteredColumns(x, mean, j, count).transpose() * y;
  }
  return product;
}

#define CCA_INSTANTIATE_CENTERED_PRODUCTS(Scalar)                           \
  template Eigen::RowVectorXd column_means(const DataMatrix<Scalar>&);      \
  template Eigen::MatrixXd centered_row_gram(const DataMatrix<Scalar>&,     \
                                             const Eigen::RowVectorXd&);    \
  template Eigen::MatrixXd centered_column_gram(const DataMatrix<Scalar>&,  \
                                                const Eigen::RowVectorXd&); \
  template Eigen::MatrixXd centered_transpose_times(                        \
      const DataMatrix<Scalar>&, const Eigen::RowVectorXd&,                 \
      const Eigen::MatrixXd&);
CCA_INSTANTIATE_CENTERED_PRODUCTS(float)
CCA_INSTANTIATE_CENTERED_PRODUCTS(double)
#undef CCA_INSTANTIATE_CENTERED_PRODUCTS

}  // namespace cca
