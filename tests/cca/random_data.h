#pragma once

// Deterministic random matrices for the cca tests (std::mt19937, never rand()).

#include <Eigen/Core>
#include <Eigen/QR>
#include <random>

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
  const Eigen::MatrixXd q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(Gaussian(rows, cols, rng))
          .householderQ();
  return q.leftCols(cols);
}

}  // namespace cca_test
