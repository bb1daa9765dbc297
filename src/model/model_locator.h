#pragma once
// Finds candide3.wfm, which is never shipped (no redistribution grant). Order:
// the path given on the command line, $CCA_CANDIDE_MODEL, ../shared/data next
// to the source tree, data/ in the source tree (where scripts/setup.sh puts
// it on a machine without ../shared), then the installed data folder.

#include <filesystem>
#include <string>
#include <vector>

namespace face {

// The folders the search is made relative to; the defaults are those of this
// build (its source tree and install prefix). Tests give their own.
struct ModelSearchRoots {
  std::filesystem::path source_dir;       // holds data/ and sits beside ../shared
  std::filesystem::path install_datadir;  // <prefix>/share/cca-tracker

  static ModelSearchRoots of_this_build();
};

// Where locate_model looks when no path is given, in order ($CCA_CANDIDE_MODEL first when set).
std::vector<std::filesystem::path> model_candidates(const ModelSearchRoots& roots);

// Throws std::runtime_error saying where it looked and where to get the model.
std::filesystem::path locate_model(const std::string& path_from_command_line,
                                   const ModelSearchRoots& roots = ModelSearchRoots::of_this_build());

}  // namespace face
