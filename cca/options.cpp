#include "cca/options.h"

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

}  // namespace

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
}

}  // namespace cca
