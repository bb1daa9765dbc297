#pragma once

// Training rows given in factored form: k rows = coefficients (k×r) · basis
// (r×n), r ≪ k, with their targets. The tracker's brightness rows are such a
// block (200 rows a stage spanning 2 to 6 directions), and the ridge solver
// forms their share of the Gram and of G from the r basis rows instead of
// the k rows (cca/ridge.h): about (m + k)² − m² fewer products per fit.

#include <Eigen/Core>

namespace cca {

struct LowRankRows {
  Eigen::MatrixXd coefficients;  // k × r
  Eigen::MatrixXf basis;         // r × n
  Eigen::MatrixXd targets;       // k × p

  Eigen::Index rows() const { return coefficients.rows(); }
  // The k × n rows themselves, in float like the data they join.
  Eigen::MatrixXf materialized() const {
    return (coefficients * basis.cast<double>()).cast<float>();
  }
};

}  // namespace cca
