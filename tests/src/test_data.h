#pragma once
// Tests that need the Candide model read it from ../shared/data (never shipped),
// or from $CCA_CANDIDE_MODEL.

#include "model/wfm_parser.h"

#include <cstdlib>
#include <string>

namespace face::testing {

inline std::string model_path() {
  if (const char* env = std::getenv("CCA_CANDIDE_MODEL"); env && *env) return env;
  return std::string(CCA_SHARED_DATA_DIR) + "/candide3.wfm";
}

inline const CandideModel& candide() {
  static const CandideModel model = load_wfm(model_path());
  return model;
}

}  // namespace face::testing
