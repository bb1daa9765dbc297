// libFuzzer target for the INIT.json reader (src/io/init_json.h).
//
// Contract under test: parse_init_json either returns an InitSpec or throws
// std::runtime_error naming the file and key. Any other exception (for
// example an nlohmann::json exception leaking out), a crash, a sanitizer
// report or a hang is a bug. Built by scripts/fuzz.sh, not by CMake.

#include "io/init_json.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // parse_init_json warns about unknown keys on std::cerr; silence it so the
  // fuzzer's own output stays readable and runs stay fast.
  std::cerr.setstate(std::ios::failbit);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const face::InitSpec spec = face::parse_init_json(text, "<fuzz>");
    // Accepted values must be as documented: finite, positive focal and depth.
    auto finite = [](float x) {
      if (!std::isfinite(x)) __builtin_trap();
    };
    if (spec.camera) {
      if (!(spec.camera->focal_px > 0.0f)) __builtin_trap();
      for (float x : {spec.camera->focal_px, spec.camera->cx, spec.camera->cy}) finite(x);
    }
    if (spec.pose) {
      const face::Pose& p = *spec.pose;
      if (!(p.tz > 0.0f)) __builtin_trap();
      for (float x : {p.rx, p.ry, p.rz, p.tx, p.ty, p.tz}) finite(x);
    }
    if (spec.shape_units)
      for (float x : *spec.shape_units) finite(x);
    for (const auto& a : spec.animation_units)
      if (a) finite(*a);
    for (const auto* pts : {&spec.vertices_2d, &spec.landmarks68})
      if (*pts)
        for (const auto& uv : **pts)
          if (!uv.allFinite()) __builtin_trap();
  } catch (const std::runtime_error&) {
    // Documented rejection of malformed input.
  }
  return 0;
}
