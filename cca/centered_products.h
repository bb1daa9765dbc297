#pragma once

// Products of a centred data matrix A = X − 1·μ computed in double over blocks
// of X, so float data (the tracker builds its m×n residual matrix in float) is
// never copied whole to double and rounding in the sums stays at double's ε.
// Pass μ = 0 for an uncentred product. Defined, and instantiated for float
// and double only, in centered_products.cpp.

#include <Eigen/Core>

namespace cca {

template <typename Scalar>
using DataMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

// Column means μ of x, accumulated in double.
template <typename Scalar>
Eigen::RowVectorXd column_means(const DataMatrix<Scalar>& x);

// A·Aᵀ (rows × rows), lower triangle only. For wide x.
template <typename Scalar>
Eigen::MatrixXd centered_row_gram(const DataMatrix<Scalar>& x,
                                  const Eigen::RowVectorXd& mean);

// Aᵀ·A (cols × cols), lower triangle only. For tall x.
template <typename Scalar>
Eigen::MatrixXd centered_column_gram(const DataMatrix<Scalar>& x,
                                     const Eigen::RowVectorXd& mean);

// A·z (rows × z.cols()); z has x.cols() rows.
template <typename Scalar>
Eigen::MatrixXd centered_times(const DataMatrix<Scalar>& x,
                               const Eigen::RowVectorXd& mean,
                               const Eigen::MatrixXd& z);

// Aᵀ·y (cols × y.cols()); y has x.rows() rows.
template <typename Scalar>
Eigen::MatrixXd centered_transpose_times(const DataMatrix<Scalar>& x,
                                         const Eigen::RowVectorXd& mean,
                                         const Eigen::MatrixXd& y);

}  // namespace cca
