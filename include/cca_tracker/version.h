#pragma once
// The version of the cca_tracker library that is loaded (the project version).

#include "cca_tracker/export.h"

#include <string>

namespace cca_tracker {

CCA_TRACKER_API std::string version();  // "0.1.0"

}  // namespace cca_tracker
