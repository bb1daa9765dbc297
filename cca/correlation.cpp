#include "cca/correlation.h"

#include <Eigen/SVD>

#include "cca/check_data.h"
#include "cca/spectrum.h"

namespace cca {

CcaResult canonical_correlation(const Eigen::MatrixXd& q1,
                                const Eigen::MatrixXd& q2,
                                const CorrelationOptions& options) {
  options.Check();
  check_paired_data("canonical_correlation", q1, q2);

  CcaResult out;
  out.mean1 = Eigen::RowVectorXd::Zero(q1.cols());
  out.mean2 = Eigen::RowVectorXd::Zero(q2.cols());
  if (options.center) {
    out.mean1 = q1.colwise().mean();
    out.mean2 = q2.colwise().mean();
  }
  const ThinSvd s1 =
      thin_svd(q1.rowwise() - out.mean1, options.relative_tolerance);
  const ThinSvd s2 =
      thin_svd(q2.rowwise() - out.mean2, options.relative_tolerance);
  out.rank1 = static_cast<int>(s1.sigma.size());
  out.rank2 = static_cast<int>(s2.sigma.size());
  if (out.rank1 == 0 || out.rank2 == 0) {
    out.W1.resize(q1.cols(), 0);
    out.W2.resize(q2.cols(), 0);
    return out;
  }

  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(s1.U.transpose() * s2.U,
                                           Eigen::ComputeThinU |
                                               Eigen::ComputeThinV);
  // Rounding can push a correlation of 1 slightly above it.
  out.correlations = svd.singularValues().cwiseMin(1.0);
  out.W1 = s1.V * s1.sigma.cwiseInverse().asDiagonal() * svd.matrixU();
  out.W2 = s2.V * s2.sigma.cwiseInverse().asDiagonal() * svd.matrixV();
  return out;
}

}  // namespace cca
