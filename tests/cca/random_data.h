#pragma once

// Deterministic random matrices for the cca tests (std::mt19937, never rand()).

#include <Eigen/Core>
#include <random>

#include "reference_decompositions.h"

namespace cca_test {

inline Eigen::MatrixXd Gaussian(Eigen::Index rows, Eigen::Index cols,
                                std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd out(rows, cols);
  for (Eigen::Index i = 0; i < out.size(); ++i) out.data()[i] = normal(rng);
  return out;
}

// rows × cols with orthonormal columns (cols <= rows).
inline Eigen::MatrixXd Orthonormal(Eigen::Index rows, Eigen::Index cols,
                                   std::mt19937& rng) {
  return OrthonormalColumns(Gaussian(rows, cols, rng));
}

}  // namespace cca_test
