#include "model/model_locator.h"

#include <cstdlib>
#include <stdexcept>

namespace face {

ModelSearchRoots ModelSearchRoots::of_this_build() { return {CCA_SOURCE_DIR, CCA_INSTALL_DATADIR}; }

std::vector<std::filesystem::path> model_candidates(const ModelSearchRoots& roots) {
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("CCA_CANDIDE_MODEL"); env && *env) candidates.emplace_back(env);
  candidates.push_back(roots.source_dir / ".." / "shared" / "data" / "candide3.wfm");
  candidates.push_back(roots.source_dir / "data" / "candide3.wfm");
  candidates.push_back(roots.install_datadir / "candide3.wfm");
  return candidates;
}

std::filesystem::path locate_model(const std::string& path_from_command_line, const ModelSearchRoots& roots) {
  if (!path_from_command_line.empty()) {
    if (!std::filesystem::is_regular_file(path_from_command_line))
      throw std::runtime_error("model file '" + path_from_command_line + "' does not exist");
    return path_from_command_line;
  }
  std::string looked;
  for (const auto& c : model_candidates(roots)) {
    if (std::filesystem::is_regular_file(c)) return c;
    looked += "\n  " + c.string();
  }
  throw std::runtime_error(
      "Candide-3 model (candide3.wfm) not found; looked at:" + looked +
      "\nscripts/setup.sh (or scripts/fetch_model.sh) downloads it into data/; or get it from J. Ahlberg's "
      "Candide page (Linköping University, http://www.icg.isy.liu.se/candide/) and pass --model PATH or set "
      "CCA_CANDIDE_MODEL");
}

}  // namespace face
