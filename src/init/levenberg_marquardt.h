#pragma once
// Levenberg-Marquardt for the small dense least-squares fits of the start
// (init/init_fit.cpp, init/landmark_sequence_fit.cpp): minimizes ‖r(θ)‖²,
// damping JᵀJ by λ·diag(JᵀJ). `residuals(θ)` returns r; `jacobian(θ, r)` its
// Jacobian at θ. Stops after `iterations`, when no damping lowers the cost,
// or when a step gains less than tolerance·max(1, ‖r‖²).

#include <Eigen/Dense>

#include <algorithm>

namespace face {

template <typename Residuals, typename Jacobian>
Eigen::VectorXd levenberg_marquardt(const Residuals& residuals, const Jacobian& jacobian, Eigen::VectorXd theta,
                                    int iterations, double tolerance) {
  double lambda = 1e-3;
  Eigen::VectorXd r = residuals(theta);
  for (int it = 0; it < iterations; ++it) {
    const Eigen::MatrixXd j = jacobian(theta, r);
    const Eigen::MatrixXd jtj = j.transpose() * j;
    const Eigen::VectorXd jtr = j.transpose() * r;
    bool improved = false;
    while (lambda < 1e8) {
      Eigen::MatrixXd damped = jtj;
      damped.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-9);
      const Eigen::VectorXd next = theta - damped.ldlt().solve(jtr);
      const Eigen::VectorXd r_next = residuals(next);
      if (r_next.allFinite() && r_next.squaredNorm() < r.squaredNorm()) {
        const double gain = r.squaredNorm() - r_next.squaredNorm();
        theta = next;
        r = r_next;
        lambda = std::max(lambda / 3.0, 1e-9);
        improved = gain >= tolerance * std::max(1.0, r.squaredNorm());
        break;
      }
      lambda *= 4.0;
    }
    if (!improved) break;
  }
  return theta;
}

}  // namespace face
