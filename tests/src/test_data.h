#pragma once
// Tests that need the Candide model read it from $CCA_CANDIDE_MODEL, else from
// ../shared/data (never shipped), else from wherever the tools find it (data/
// of the source tree on a machine where scripts/setup.sh downloaded it).

#include "model/model_locator.h"
#include "model/wfm_parser.h"

#include <cstdlib>
#include <filesystem>
#include <string>

namespace face::testing {

inline std::string model_path() {
  if (const char* env = std::getenv("CCA_CANDIDE_MODEL"); env && *env) return env;
  const std::string shared = std::string(CCA_SHARED_DATA_DIR) + "/candide3.wfm";
  if (std::filesystem::is_regular_file(shared)) return shared;
  return locate_model("").string();
}

inline const CandideModel& candide() {
  static const CandideModel model = load_wfm(model_path());
  return model;
}

}  // namespace face::testing
