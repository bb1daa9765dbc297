#include "cca/ridge.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "cca/lanczos.h"
#include "cca/row_gram.h"

namespace cca {
namespace {

std::vector<Eigen::Index> AllRows(Eigen::Index count) {
  std::vector<Eigen::Index> rows(static_cast<std::size_t>(count));
  std::iota(rows.begin(), rows.end(), Eigen::Index{0});
  return rows;
}

// Rows of A = X − 1·μ that are not all zero. A zero row of A adds a zero row
// and column to the Gram and nothing to A1ᵀ·Y, so leaving it out changes
// neither λ nor G, whatever its row of A2 (the tracker's mouth and eye SFIs
// do not see the other region's states: about a quarter of their rows).
template <typename Scalar>
std::vector<Eigen::Index> NonzeroRows(const DataMatrix<Scalar>& x,
                                      const Eigen::RowVectorXd& mean) {
  // largest |x_ij − μ_j| per row, in Scalar: the difference of two distinct
  // floating-point values is never 0 (gradual underflow), and the data are
  // finite (checked before).
  Eigen::Array<Scalar, Eigen::Dynamic, 1> largest =
      Eigen::Array<Scalar, Eigen::Dynamic, 1>::Zero(x.rows());
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    // If μ_j is not a Scalar value no entry of the column equals it.
    const auto mu = static_cast<Scalar>(mean(j));
    if (static_cast<double>(mu) != mean(j)) return AllRows(x.rows());
    largest = largest.max((x.col(j).array() - mu).abs());
  }
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    if (largest(i) > 0) rows.push_back(i);
  }
  return rows;
}

// The Gram of the listed rows of A (lower triangle): rows × rows when wide,
// else the cols × cols Gram of those rows.
template <typename Scalar>
Eigen::MatrixXd Gram(const DataMatrix<Scalar>& x, const Eigen::RowVectorXd& mean,
                     const std::vector<Eigen::Index>& rows, bool wide,
                     GramPrecision precision) {
  if (!wide) return centered_column_gram(x, mean);  // zero rows add nothing
  if constexpr (std::is_same_v<Scalar, float>) {
    if (precision == GramPrecision::kFloatBlocks) {
      return row_gram_float_blocks(x, mean, rows);
    }
  }
  // Rows ascending, so the lower triangle maps onto the lower triangle.
  return centered_row_gram(x, mean)(rows, rows);
}

// λ = ridge·(the Gram's largest eigenvalue), then Gram + λI factorized in
// place (lower triangle; no second matrix: its fresh pages cost more than the
// copy on the project's VM). False, and nothing factorized, when the Gram is 0.
struct DampedGram {
  double sigma_max = 0;
  bool Factorize(Eigen::MatrixXd& gram, double ridge) {
    // Enough steps to be exact in the worst case; on the tracker's Grams,
    // whose spectrum falls off fast, it stops after about 10.
    LanczosOptions lanczos;
    lanczos.max_steps = static_cast<int>(gram.rows());
    const LanczosResult top = largest_eigenvalue(gram, lanczos);
    if (!top.converged) {
      throw std::logic_error("ridge_cholesky: Lanczos did not converge in " +
                             std::to_string(top.steps) + " steps");
    }
    if (!(top.value > 0.0)) return false;
    sigma_max = std::sqrt(top.value);
    gram.diagonal().array() += ridge * top.value;
    llt.emplace(gram);
    if (llt->info() != Eigen::Success) {
      throw std::runtime_error(
          "ridge_cholesky: Gram + λI is not positive definite");
    }
    return true;
  }
  std::optional<Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower>> llt;
};

void CheckRidge(double ridge, Eigen::Index rows, Eigen::Index cols,
                const Eigen::RowVectorXd& mean, const Eigen::MatrixXd& a2) {
  if (!(ridge > 0.0) || rows != a2.rows() || mean.size() != cols) {
    std::ostringstream message;
    message << "ridge_cholesky: needs ridge > 0 and matching sizes (ridge "
            << ridge << ", data " << rows << "x" << cols << ", mean "
            << mean.size() << ", outputs " << a2.rows() << "x" << a2.cols()
            << ")";
    throw std::invalid_argument(message.str());
  }
}

}  // namespace

template <typename Scalar>
RidgeSolution ridge_cholesky(const DataMatrix<Scalar>& x,
                             const Eigen::RowVectorXd& mean,
                             const Eigen::MatrixXd& a2, double ridge,
                             GramPrecision precision) {
  CheckRidge(ridge, x.rows(), x.cols(), mean, a2);
  const bool wide = x.rows() <= x.cols();
  const std::vector<Eigen::Index> rows = NonzeroRows(x, mean);
  RidgeSolution out;
  out.G = Eigen::MatrixXd::Zero(x.cols(), a2.cols());
  if (rows.empty()) return out;  // A1 = 0: G = 0
  Eigen::MatrixXd gram = Gram(x, mean, rows, wide, precision);
  DampedGram damped;
  if (!damped.Factorize(gram, ridge)) return out;
  out.sigma_max = damped.sigma_max;
  if (wide) {
    // Y is zero on the rows left out: they would multiply zero rows of A1.
    Eigen::MatrixXd y = Eigen::MatrixXd::Zero(x.rows(), a2.cols());
    const Eigen::MatrixXd a2_kept = a2(rows, Eigen::all);
    y(rows, Eigen::all) = Eigen::MatrixXd(damped.llt->solve(a2_kept));
    out.G = centered_transpose_times(x, mean, y);
  } else {
    out.G = damped.llt->solve(centered_transpose_times(x, mean, a2));
  }
  return out;
}

RidgeSolution ridge_cholesky(const Eigen::MatrixXf& x, const LowRankRows& more,
                             const Eigen::RowVectorXd& mean,
                             const Eigen::MatrixXd& a2, double ridge) {
  const Eigen::Index m = x.rows(), k = more.rows(), n = x.cols();
  CheckRidge(ridge, m + k, n, mean, a2);
  if (m + k > n || more.basis.cols() != n ||
      more.basis.rows() != more.coefficients.cols()) {
    throw std::invalid_argument(
        "ridge_cholesky: the factored rows need a wide problem and a basis "
        "of the data's width");
  }
  // The factored rows centred: C·Φ − 1·μ = C'·Φ' with C' = [C, −1] and
  // Φ' = [Φ; μ], so their products with anything go through Φ' (r + 1 rows).
  const Eigen::Index r = more.basis.rows();
  Eigen::MatrixXd basis(r + 1, n);
  basis.topRows(r) = more.basis.cast<double>();
  basis.row(r) = mean;
  Eigen::MatrixXd coefficients(k, r + 1);
  coefficients.leftCols(r) = more.coefficients;
  coefficients.col(r).setConstant(-1.0);

  const std::vector<Eigen::Index> rows = NonzeroRows(x, mean);
  const auto s = static_cast<Eigen::Index>(rows.size());
  // [A_s A_sᵀ, ·; C'Φ'A_sᵀ, C'Φ'Φ'ᵀC'ᵀ], lower triangle.
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(s + k, s + k);
  if (s > 0) gram.topLeftCorner(s, s) = row_gram_float_blocks(x, mean, rows);
  const Eigen::MatrixXd a_basis = centered_times(x, mean, basis.transpose());
  gram.bottomLeftCorner(k, s) = coefficients * a_basis(rows, Eigen::all).transpose();
  gram.bottomRightCorner(k, k) =
      coefficients * (basis * basis.transpose()) * coefficients.transpose();

  RidgeSolution out;
  out.G = Eigen::MatrixXd::Zero(n, a2.cols());
  DampedGram damped;
  if (!damped.Factorize(gram, ridge)) return out;
  out.sigma_max = damped.sigma_max;
  Eigen::MatrixXd a2_kept(s + k, a2.cols());
  a2_kept.topRows(s) = a2(rows, Eigen::all);
  a2_kept.bottomRows(k) = a2.bottomRows(k);
  const Eigen::MatrixXd y_kept = damped.llt->solve(a2_kept);
  // G = A_sᵀ·Y_s + Φ'ᵀ·(C'ᵀ·Y_k), Y zero on the states' rows left out.
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(m, a2.cols());
  y(rows, Eigen::all) = y_kept.topRows(s);
  out.G = centered_transpose_times(x, mean, y);
  out.G.noalias() += basis.transpose() * (coefficients.transpose() * y_kept.bottomRows(k));
  return out;
}

template RidgeSolution ridge_cholesky(const DataMatrix<float>&,
                                      const Eigen::RowVectorXd&,
                                      const Eigen::MatrixXd&, double,
                                      GramPrecision);
template RidgeSolution ridge_cholesky(const DataMatrix<double>&,
                                      const Eigen::RowVectorXd&,
                                      const Eigen::MatrixXd&, double,
                                      GramPrecision);

}  // namespace cca
