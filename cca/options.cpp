#include "cca/options.h"

#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cca {
namespace {

// Written as !(in range) so that NaN fails every check.
template <typename T>
void Require(bool ok, const char* field, const char* rule, T value) {
  if (ok) return;
  std::ostringstream message;
  message << field << " must be " << rule << ", got " << value;
  throw std::invalid_argument(message.str());
}

void CheckTolerance(const char* field, double value) {
  Require(value >= 0.0 && value < 1.0, field, "in [0, 1)", value);
}

struct SolverName {
  RegressionSolver solver;
  const char* name;
};
constexpr SolverName kSolverNames[] = {
    {RegressionSolver::kAuto, "auto"},
    {RegressionSolver::kSpectral, "spectral"},
    {RegressionSolver::kRidgeCholesky, "ridge-cholesky"},
};

bool CholeskyApplies(const RegressionOptions& o) {
  return o.ridge > 0.0 && o.energy_kept == 1.0 && o.max_rank == 0;
}

}  // namespace

const char* regression_solver_name(RegressionSolver solver) {
  for (const SolverName& entry : kSolverNames) {
    if (entry.solver == solver) return entry.name;
  }
  throw std::invalid_argument("regression_solver_name: not a RegressionSolver");
}

RegressionSolver parse_regression_solver(const char* name) {
  const std::string wanted = name ? name : "";
  std::string accepted;
  for (const SolverName& entry : kSolverNames) {
    if (wanted == entry.name) return entry.solver;
    accepted += accepted.empty() ? entry.name : std::string(", ") + entry.name;
  }
  throw std::invalid_argument("regression solver must be one of " + accepted +
                              ", got '" + wanted + "'");
}

void CorrelationOptions::Check() const {
  CheckTolerance("CorrelationOptions::relative_tolerance", relative_tolerance);
}

void RegressionOptions::Check() const {
  CheckTolerance("RegressionOptions::relative_tolerance", relative_tolerance);
  Require(energy_kept > 0.0 && energy_kept <= 1.0,
          "RegressionOptions::energy_kept", "in (0, 1]", energy_kept);
  Require(max_rank >= 0, "RegressionOptions::max_rank", ">= 0 (0 = no cap)",
          max_rank);
  Require(ridge >= 0.0 && ridge < 1e300, "RegressionOptions::ridge",
          "finite and >= 0", ridge);
  const int solver_index = static_cast<int>(solver);
  Require(solver_index >= 0 && solver_index < static_cast<int>(std::size(kSolverNames)),
          "RegressionOptions::solver", "a RegressionSolver", solver_index);
  if (solver == RegressionSolver::kRidgeCholesky && !CholeskyApplies(*this)) {
    throw std::invalid_argument(
        "RegressionOptions::solver ridge-cholesky needs ridge > 0, "
        "energy_kept = 1 and max_rank = 0 (got ridge " +
        std::to_string(ridge) + ", energy_kept " + std::to_string(energy_kept) +
        ", max_rank " + std::to_string(max_rank) + "); use spectral");
  }
}

RegressionSolver RegressionOptions::ResolvedSolver(std::ptrdiff_t rows,
                                                   std::ptrdiff_t cols) const {
  if (solver != RegressionSolver::kAuto) return solver;
  // Without weight_by_correlation, kSpectral's G equals the ridge fit only
  // when every canonical correlation is 1; wide data of full row rank (the
  // tracker's) have that, tall data in general do not.
  const bool same_g = weight_by_correlation || rows <= cols;
  return CholeskyApplies(*this) && same_g ? RegressionSolver::kRidgeCholesky
                                          : RegressionSolver::kSpectral;
}

}  // namespace cca
