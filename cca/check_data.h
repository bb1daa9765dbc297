#pragma once

// Input validation shared by canonical_correlation and fit_regression: a bad
// training set must fail loudly before it silently poisons G with NaN.

#include <Eigen/Core>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cca {

// x·0 is 0 for finite x and NaN for NaN or ±∞, and a sum of zeros is 0: one
// vectorized reduction (Eigen's allFinite reduces booleans, entry by entry,
// which on the tracker's 10 MB training matrix took a few milliseconds).
template <typename Derived>
bool all_finite(const Eigen::DenseBase<Derived>& x) {
  using Scalar = typename Derived::Scalar;
  return (x.derived().array() * Scalar(0)).sum() == Scalar(0);
}

template <typename Scalar>
void check_paired_data(
    const char* caller,
    const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& first,
    const Eigen::MatrixXd& second) {
  std::ostringstream problem;
  if (first.rows() != second.rows()) {
    problem << "row counts differ (" << first.rows() << " vs " << second.rows()
            << "); rows are paired observations";
  } else if (first.size() == 0 || second.size() == 0) {
    problem << "empty data (" << first.rows() << "x" << first.cols() << ", "
            << second.rows() << "x" << second.cols() << ")";
  } else if (!all_finite(first) || !all_finite(second)) {
    problem << "data contain NaN or infinity";
  } else {
    return;
  }
  throw std::invalid_argument(std::string(caller) + ": " + problem.str());
}

}  // namespace cca
