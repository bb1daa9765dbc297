#include "cca/ridge.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <numeric>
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

}  // namespace

template <typename Scalar>
RidgeSolution ridge_cholesky(const DataMatrix<Scalar>& x,
                             const Eigen::RowVectorXd& mean,
                             const Eigen::MatrixXd& a2, double ridge,
                             GramPrecision precision) {
  if (!(ridge > 0.0) || x.rows() != a2.rows() || mean.size() != x.cols()) {
    std::ostringstream message;
    message << "ridge_cholesky: needs ridge > 0 and matching sizes (ridge "
            << ridge << ", data " << x.rows() << "x" << x.cols() << ", mean "
            << mean.size() << ", outputs " << a2.rows() << "x" << a2.cols()
            << ")";
    throw std::invalid_argument(message.str());
  }
  const bool wide = x.rows() <= x.cols();
  const std::vector<Eigen::Index> rows = NonzeroRows(x, mean);
  RidgeSolution out;
  out.G = Eigen::MatrixXd::Zero(x.cols(), a2.cols());
  if (rows.empty()) return out;  // A1 = 0: G = 0
  Eigen::MatrixXd gram = Gram(x, mean, rows, wide, precision);

  // Enough steps to be exact in the worst case; on the tracker's Grams,
  // whose spectrum falls off fast, it stops after about 10.
  LanczosOptions lanczos;
  lanczos.max_steps = static_cast<int>(gram.rows());
  const LanczosResult top = largest_eigenvalue(gram, lanczos);
  if (!top.converged) {
    throw std::logic_error("ridge_cholesky: Lanczos did not converge in " +
                           std::to_string(top.steps) + " steps");
  }
  if (!(top.value > 0.0)) return out;
  out.sigma_max = std::sqrt(top.value);

  gram.diagonal().array() += ridge * top.value;
  // Factorized in place: no second m × m matrix (its fresh pages cost more
  // than the copy on the project's VM).
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(gram);
  if (llt.info() != Eigen::Success) {
    throw std::runtime_error(
        "ridge_cholesky: Gram + λI is not positive definite");
  }
  if (wide) {
    // Y is zero on the rows left out: they would multiply zero rows of A1.
    Eigen::MatrixXd y = Eigen::MatrixXd::Zero(x.rows(), a2.cols());
    const Eigen::MatrixXd a2_kept = a2(rows, Eigen::all);
    y(rows, Eigen::all) = Eigen::MatrixXd(llt.solve(a2_kept));
    out.G = centered_transpose_times(x, mean, y);
  } else {
    out.G = llt.solve(centered_transpose_times(x, mean, a2));
  }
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
