#pragma once
// Reader for Candide .wfm files (plain text, Latin-1; '#' lines are comments or
// section headers; blank lines ignored). Sections, in order: VERTEX LIST, FACE
// LIST, ANIMATION UNITS LIST, SHAPE UNITS LIST, ANIMATION PARAMETERS, SHAPE
// PARAMETERS, TEXTURE, GLOBAL MOTION, END OF FILE.
//
// Any malformed input throws ModelError naming the file, the line and what was
// expected; a model is returned whole or not at all.

#include "model/candide_model.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace face {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `source_name` is used in messages only (a path, or "<memory>").
CandideModel parse_wfm(std::string_view text, const std::string& source_name);
CandideModel load_wfm(const std::filesystem::path& path);

}  // namespace face
