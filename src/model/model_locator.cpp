#include "model/model_locator.h"

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace face {

std::filesystem::path locate_model(const std::string& path_from_command_line) {
  if (!path_from_command_line.empty()) {
    if (!std::filesystem::is_regular_file(path_from_command_line))
      throw std::runtime_error("model file '" + path_from_command_line + "' does not exist");
    return path_from_command_line;
  }
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("CCA_CANDIDE_MODEL"); env && *env) candidates.emplace_back(env);
  candidates.emplace_back(std::filesystem::path(CCA_SOURCE_DIR) / ".." / "shared" / "data" / "candide3.wfm");
  candidates.emplace_back(std::filesystem::path(CCA_INSTALL_DATADIR) / "candide3.wfm");
  std::string looked;
  for (const auto& c : candidates) {
    if (std::filesystem::is_regular_file(c)) return c;
    looked += "\n  " + c.string();
  }
  throw std::runtime_error(
      "Candide-3 model (candide3.wfm) not found; looked at:" + looked +
      "\nGet it from J. Ahlberg's Candide page (Linköping University, "
      "http://www.icg.isy.liu.se/candide/) and pass --model PATH or set CCA_CANDIDE_MODEL");
}

}  // namespace face
