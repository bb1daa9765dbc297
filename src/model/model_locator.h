#pragma once
// Finds candide3.wfm, which is never shipped (no redistribution grant). Order:
// the path given on the command line, $CCA_CANDIDE_MODEL, ../shared/data next
// to the source tree, then the installed data folder.

#include <filesystem>
#include <string>

namespace face {

// Throws std::runtime_error saying where it looked and where to get the model.
std::filesystem::path locate_model(const std::string& path_from_command_line);

}  // namespace face
