#include "cca/spectrum.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "cca/options.h"

namespace cca {

GramSpectrum spectrum_from_gram(const Eigen::MatrixXd& gram,
                                double relative_tolerance) {
  if (gram.rows() != gram.cols()) {
    throw std::invalid_argument("spectrum_from_gram: Gram matrix is not square");
  }
  const Eigen::Index size = gram.rows();
  GramSpectrum out{Eigen::MatrixXd(size, 0), Eigen::VectorXd(0)};
  if (size == 0) return out;

  // Eigenvalues come out ascending; rounding can make the null ones negative.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("spectrum_from_gram: eigensolver did not converge");
  }
  const Eigen::VectorXd& lambda = solver.eigenvalues();
  const double lambda_max = lambda(size - 1);
  if (!(lambda_max > 0.0)) return out;

  const double t = std::max(relative_tolerance, kGramToleranceFloor);
  const double lambda_min = t * t * lambda_max;
  Eigen::Index rank = 0;
  while (rank < size && lambda(size - 1 - rank) >= lambda_min) ++rank;

  out.vectors = solver.eigenvectors().rightCols(rank).rowwise().reverse();
  out.sigma = lambda.tail(rank).reverse().cwiseSqrt();
  return out;
}

ThinSvd thin_svd(const Eigen::MatrixXd& a, double relative_tolerance) {
  ThinSvd out;
  const bool wide = a.rows() <= a.cols();
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(wide ? a.rows() : a.cols(),
                                               wide ? a.rows() : a.cols());
  if (wide) {
    gram.selfadjointView<Eigen::Lower>().rankUpdate(a);
  } else {
    gram.selfadjointView<Eigen::Lower>().rankUpdate(a.transpose());
  }
  GramSpectrum spectrum = spectrum_from_gram(gram, relative_tolerance);
  const Eigen::VectorXd inverse_sigma = spectrum.sigma.cwiseInverse();
  if (wide) {
    out.V = a.transpose() * spectrum.vectors * inverse_sigma.asDiagonal();
    out.U = std::move(spectrum.vectors);
  } else {
    out.U = a * spectrum.vectors * inverse_sigma.asDiagonal();
    out.V = std::move(spectrum.vectors);
  }
  out.sigma = std::move(spectrum.sigma);
  return out;
}

Eigen::Index truncated_rank(const Eigen::VectorXd& sigma, double energy_kept,
                            int max_rank) {
  Eigen::Index rank = sigma.size();
  if (energy_kept < 1.0 && rank > 0) {
    const double target = energy_kept * sigma.squaredNorm();
    double energy = 0.0;
    rank = 0;
    while (rank < sigma.size() && energy < target) {
      energy += sigma(rank) * sigma(rank);
      ++rank;
    }
  }
  if (max_rank > 0) rank = std::min<Eigen::Index>(rank, max_rank);
  return rank;
}

}  // namespace cca
