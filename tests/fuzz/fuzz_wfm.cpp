// libFuzzer target for the .wfm reader (src/model/wfm_parser.h).
//
// Contract under test: parse_wfm either returns a model or throws
// face::ModelError. Any other exception, a crash, a sanitizer report, a hang
// or a huge allocation is a bug. Only ModelError is caught, so anything else
// escapes and libFuzzer reports it. Built by scripts/fuzz.sh, not by CMake.

#include "model/wfm_parser.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const face::CandideModel model = face::parse_wfm(text, "<fuzz>");
    // A returned model must be whole: every index it holds is in range.
    // Every number it holds is finite.
    const int n = static_cast<int>(model.vertices.size());
    for (const auto& p : model.vertices)
      if (!p.allFinite()) __builtin_trap();
    for (const auto& tri : model.triangles)
      for (int v : tri)
        if (v < 0 || v >= n) __builtin_trap();
    for (const auto* units : {&model.animation_units, &model.shape_units})
      for (const auto& unit : *units) {
        if (unit.vertex.size() != unit.delta.size()) __builtin_trap();
        for (int v : unit.vertex)
          if (v < 0 || v >= n) __builtin_trap();
        for (const auto& d : unit.delta)
          if (!d.allFinite()) __builtin_trap();
      }
  } catch (const face::ModelError&) {
    // Documented rejection of malformed input.
  }
  return 0;
}
